! floes_mod (coupler/fortran/floes_mod.f90) from gfortran: names, units, grid, round trips
! with 1-based indices and (nx, ny) arrays, and error codes with messages.
!   test_floes_mod SCENE.yaml        (coupler/examples/slab_scene.yaml: 16 x 8 cells)
program test_floes_mod
  use, intrinsic :: iso_c_binding, only: c_ptr, c_double
  use, intrinsic :: iso_fortran_env, only: error_unit
  use floes_mod
  implicit none
  character(len=4096) :: scene
  character(len=64) :: s
  character(len=4) :: short
  type(c_ptr) :: h
  integer :: n, shape(2), failures, i, j, ierr
  real(c_double) :: t, sst(16, 8), back(16, 8), flat(128), wrong(10), two(2), spacing(2)
  real(c_double), pointer :: p2(:, :)

  failures = 0
  call get_command_argument(1, scene)
  h = floes_create()

  ierr = floes_initialize(h, '/nonexistent/scene.yaml')
  call expect(ierr == FLOES_ECONFIG, 'missing file code')
  call expect(index(floes_last_error(h), '/nonexistent/scene.yaml') > 0, 'missing file message')
  ierr = floes_update(h)
  call expect(ierr == FLOES_ESTATE, 'update before initialize')

  ierr = floes_initialize(h, trim(scene))
  if (ierr /= FLOES_OK) write (error_unit, '(A)') floes_last_error(h)
  call expect(ierr == FLOES_OK, 'initialize')
  ierr = floes_get_component_name(h, s)
  call expect(ierr == FLOES_OK .and. s == 'floes', 'component name')
  ierr = floes_get_input_item_count(h, n)
  call expect(ierr == FLOES_OK .and. n == 17, 'input count')
  ierr = floes_get_output_item_count(h, n)
  call expect(ierr == FLOES_OK .and. n == 21, 'output count')
  ierr = floes_get_input_var_name(h, 1, s)
  call expect(ierr == FLOES_OK .and. s == 'So_t', 'first input')
  ierr = floes_get_output_var_name(h, 1, s)
  call expect(ierr == FLOES_OK .and. s == 'Si_ifrac', 'first output')
  ierr = floes_get_input_var_name(h, 18, s)
  call expect(ierr == FLOES_EARGUMENT, 'input 18 does not exist')
  ierr = floes_get_var_units(h, 'Fioi_meltw', s)
  call expect(ierr == FLOES_OK .and. s == 'kg m-2 s-1', 'units')
  ierr = floes_get_var_units(h, 'Fioi_meltw', short)
  call expect(ierr == FLOES_EARGUMENT, 'short string')
  call expect(index(floes_last_error(h), 'too short') > 0, 'short string message')
  ierr = floes_get_var_type(h, 'So_t', s)
  call expect(ierr == FLOES_OK .and. s == 'double', 'type')
  ierr = floes_get_var_location(h, 'So_t', s)
  call expect(ierr == FLOES_OK .and. s == 'node', 'location')
  ierr = floes_get_var_nbytes(h, 'So_t', n)
  call expect(ierr == FLOES_OK .and. n == 8 * 128, 'nbytes')
  ierr = floes_get_grid_type(h, 0, s)
  call expect(ierr == FLOES_OK .and. s == 'uniform_rectilinear', 'grid type')
  ierr = floes_get_grid_shape(h, 0, shape)
  call expect(ierr == FLOES_OK .and. all(shape == [8, 16]), 'shape')
  ierr = floes_get_grid_spacing(h, 0, spacing)
  call expect(ierr == FLOES_OK .and. all(spacing == [1.0d4, 1.0d4]), 'spacing')
  ierr = floes_get_time_units(h, s)
  call expect(ierr == FLOES_OK .and. s == 's', 'time units')
  ierr = floes_get_time_step(h, t)
  call expect(ierr == FLOES_OK .and. t == 3600.0d0, 'time step')
  ierr = floes_get_end_time(h, t)
  call expect(ierr == FLOES_OK .and. t == 86400.0d0, 'end time')

  ! (nx, ny) arrays in, flat arrays out: the same layout.
  do j = 1, 8
    do i = 1, 16
      sst(i, j) = 271.0d0 + 0.01d0 * i + 0.1d0 * j
    end do
  end do
  ierr = floes_set_value(h, 'So_t', sst)
  call expect(ierr == FLOES_OK, 'set_value 2d')
  ierr = floes_get_value(h, 'So_t', back)
  call expect(ierr == FLOES_OK .and. all(back == sst), 'round trip')
  ierr = floes_get_value(h, 'So_t', flat)
  call expect(ierr == FLOES_OK .and. all(flat == reshape(sst, [128])), 'flat layout')
  ierr = floes_get_value_ptr(h, 'So_t', p2)
  call expect(ierr == FLOES_OK .and. all(p2 == sst), 'pointer')
  call expect(all(shape_of(p2) == [16, 8]), 'pointer shape (nx, ny)')
  ! 1-based indices: 1 is (1, 1), 128 is (16, 8), 17 is (1, 2).
  ierr = floes_set_value_at_indices(h, 'So_t', [1, 17], [280.0d0, 281.0d0])
  call expect(ierr == FLOES_OK, 'set at indices')
  call expect(p2(1, 1) == 280.0d0 .and. p2(1, 2) == 281.0d0, 'indices are 1-based, (nx, ny)')
  ierr = floes_get_value_at_indices(h, 'So_t', two, [128, 17])
  call expect(ierr == FLOES_OK .and. two(1) == sst(16, 8) .and. two(2) == 281.0d0, 'get at indices')
  ierr = floes_get_value_at_indices(h, 'So_t', two, [0, 1])
  call expect(ierr == FLOES_EARGUMENT, 'index 0')
  call expect(index(floes_last_error(h), 'outside the grid') > 0, 'index message')

  ! Errors: wrong sizes, unknown names, outputs, bad times.
  ierr = floes_get_value(h, 'So_t', wrong)
  call expect(ierr == FLOES_EARGUMENT, 'wrong size code')
  call expect(index(floes_last_error(h), 'has 10 elements') > 0, 'wrong size message')
  ierr = floes_get_value(h, 'So_tt', flat)
  call expect(ierr == FLOES_EARGUMENT, 'unknown name code')
  call expect(index(floes_last_error(h), "did you mean 'So_t'") > 0, 'unknown name message')
  ierr = floes_set_value(h, 'Si_ifrac', flat)
  call expect(ierr == FLOES_EARGUMENT, 'output cannot be set')
  ierr = floes_update_until(h, 5400.0d0)
  call expect(ierr == FLOES_EARGUMENT, 'half interval')
  call expect(index(floes_last_error(h), 'whole number') > 0, 'half interval message')
  ierr = floes_update_until(h, 7200.0d0)
  call expect(ierr == FLOES_OK, 'update_until')
  ierr = floes_get_current_time(h, t)
  call expect(ierr == FLOES_OK .and. t == 7200.0d0, 'current time')
  ierr = floes_update_until(h, 3600.0d0)
  call expect(ierr == FLOES_EARGUMENT, 'time in the past')
  call expect(index(floes_last_error(h), 'before the current time') > 0, 'past message')

  ierr = floes_finalize(h)
  call expect(ierr == FLOES_OK, 'finalize')
  ierr = floes_finalize(h)
  call expect(ierr == FLOES_ESTATE, 'finalize twice')
  call floes_destroy(h)

  if (failures > 0) then
    write (error_unit, '(I0,A)') failures, ' check(s) failed'
    error stop 1
  end if
  print '(A)', 'test_floes_mod: all checks passed'

contains

  subroutine expect(ok, what)
    logical, intent(in) :: ok
    character(len=*), intent(in) :: what
    if (.not. ok) then
      failures = failures + 1
      write (error_unit, '(A,A)') 'FAILED: ', what
    end if
  end subroutine

  function shape_of(a) result(s)
    real(c_double), intent(in) :: a(:, :)
    integer :: s(2)
    s = [size(a, 1), size(a, 2)]
  end function

end program test_floes_mod
