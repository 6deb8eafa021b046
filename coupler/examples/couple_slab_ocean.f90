! Coupling example in Fortran: the same host as couple_slab_ocean.cpp — a slab mixed-layer
! ocean with data winds — driving floes through floes_mod, one coupling interval per
! floes_update (docs/user-guide-coupling.md). The ocean formulas are those of
! slab_ocean.hpp, term by term and in the same order, so both hosts give bit-identical
! answers.
!
!   floes_couple_f90 CONFIG.yaml [RESULT.txt]
!
! Fields are held as (nx, ny) arrays: the model's layout (C index j * nx + i).
program couple_slab_ocean
  use, intrinsic :: iso_c_binding, only: c_ptr, c_double
  use, intrinsic :: iso_fortran_env, only: int64, error_unit
  use floes_mod
  implicit none

  ! Slab ocean and data winds (SlabOceanParams in slab_ocean.hpp).
  real(c_double), parameter :: depth = 30.0d0            ! m, mixed-layer depth H
  real(c_double), parameter :: rho_water = 1026.0d0      ! kg m-3
  real(c_double), parameter :: cp_water = 4218.0d0       ! J kg-1 K-1
  real(c_double), parameter :: open_water_flux = -20.0d0 ! W m-2, Q_ow
  real(c_double), parameter :: damping_time = 172800.0d0 ! s
  real(c_double), parameter :: background_speed = 0.1d0 ! m s-1, U_bg
  real(c_double), parameter :: initial_sst = 271.45d0    ! K
  real(c_double), parameter :: initial_sss = 34.0d0      ! psu
  real(c_double), parameter :: wind_u = 10.0d0           ! m s-1
  real(c_double), parameter :: wind_v = 4.0d0            ! m s-1
  real(c_double), parameter :: wind_ramp = 43200.0d0     ! s

  character(len=4096) :: config_file, result_file
  character(len=32), parameter :: exports(12) = [character(len=32) :: &
       'Si_ifrac', 'Si_vice', 'Si_vsno', 'Si_t', 'Faii_taux', 'Faii_tauy', &
       'Fioi_taux', 'Fioi_tauy', 'Fioi_melth', 'Fioi_swpen', 'Fioi_meltw', 'Fioi_salt']
  type(c_ptr) :: h
  integer :: shape(2), nx, ny, i, j, k, nsteps, step, unit
  real(c_double), allocatable :: xc(:), yc(:), area1(:), area(:, :)
  integer, allocatable :: mask1(:), mask(:, :)
  real(c_double), allocatable, dimension(:, :) :: sst, sss, u, v, u_bg, v_bg, sa_u, sa_v, work
  real(c_double), pointer, dimension(:, :) :: ifrac, melth, swpen, meltw, taux, tauy
  real(c_double) :: dt, t_start, t_end, t, y_mid, y_half, x_mid, x_half, ramp
  real(c_double) :: heat_capacity, mass, a, q_ice, q, fw, heat_from_ice, water_from_ice, ice_area

  if (command_argument_count() < 1) then
    write (error_unit, '(A)') 'usage: floes_couple_f90 CONFIG.yaml [RESULT.txt]'
    stop 2
  end if
  call get_command_argument(1, config_file)
  result_file = ''
  if (command_argument_count() > 1) call get_command_argument(2, result_file)

  h = floes_create()
  call check(floes_initialize(h, trim(config_file)))

  ! The grid (BMI order: shape = [ny, nx]).
  call check(floes_get_grid_shape(h, 0, shape))
  ny = shape(1)
  nx = shape(2)
  allocate (xc(nx), yc(ny), area1(nx * ny), mask1(nx * ny))
  call check(floes_get_grid_x(h, 0, xc))
  call check(floes_get_grid_y(h, 0, yc))
  call check(floes_get_grid_cell_area(h, 0, area1))
  call check(floes_get_grid_mask(h, 0, mask1))
  area = reshape(area1, [nx, ny])
  mask = reshape(mask1, [nx, ny])

  ! Ocean state and background shear current u_bg = U_bg (y - y_mid) / (L_y / 2).
  allocate (sst(nx, ny), sss(nx, ny), u(nx, ny), v(nx, ny), u_bg(nx, ny), v_bg(nx, ny), &
       sa_u(nx, ny), sa_v(nx, ny), work(nx, ny))
  sst = initial_sst
  sss = initial_sss
  u_bg = 0.0d0
  v_bg = 0.0d0
  sa_u = 0.0d0
  sa_v = 0.0d0
  y_mid = 0.5d0 * (yc(1) + yc(ny))
  y_half = 0.5d0 * (yc(ny) - yc(1))
  do j = 1, ny
    do i = 1, nx
      if (mask(i, j) == 1) u_bg(i, j) = background_speed * ((yc(j) - y_mid) / y_half)
    end do
  end do
  u = u_bg
  v = v_bg
  heat_from_ice = 0.0d0
  water_from_ice = 0.0d0

  ! floes' exports, viewed in place as (nx, ny) arrays (refreshed by each update).
  call check(floes_get_value_ptr(h, 'Si_ifrac', ifrac))
  call check(floes_get_value_ptr(h, 'Fioi_melth', melth))
  call check(floes_get_value_ptr(h, 'Fioi_swpen', swpen))
  call check(floes_get_value_ptr(h, 'Fioi_meltw', meltw))
  call check(floes_get_value_ptr(h, 'Fioi_taux', taux))
  call check(floes_get_value_ptr(h, 'Fioi_tauy', tauy))

  call check(floes_get_time_step(h, dt))
  call check(floes_get_start_time(h, t_start))
  call check(floes_get_end_time(h, t_end))
  nsteps = nint((t_end - t_start) / dt)
  heat_capacity = (rho_water * cp_water) * depth
  mass = rho_water * depth
  x_mid = 0.5d0 * (xc(1) + xc(nx))
  x_half = 0.5d0 * (xc(nx) - xc(1))

  do step = 1, nsteps
    ! Data winds at the start of the interval.
    call check(floes_get_current_time(h, t))
    ramp = min(1.0d0, t / wind_ramp)
    do j = 1, ny
      do i = 1, nx
        sa_u(i, j) = wind_u * ramp
        sa_v(i, j) = wind_v * ((xc(i) - x_mid) / x_half)
      end do
    end do
    call check(floes_set_value(h, 'So_t', sst))
    call check(floes_set_value(h, 'So_s', sss))
    call check(floes_set_value(h, 'So_u', u))
    call check(floes_set_value(h, 'So_v', v))
    call check(floes_set_value(h, 'Sa_u', sa_u))
    call check(floes_set_value(h, 'Sa_v', sa_v))
    call check(floes_update(h))

    ! Slab ocean over the interval, with the fluxes floes returned.
    do j = 1, ny
      do i = 1, nx
        if (mask(i, j) /= 1) cycle
        a = ifrac(i, j)
        q_ice = a * (melth(i, j) + swpen(i, j))
        q = q_ice + (1.0d0 - a) * open_water_flux
        fw = a * meltw(i, j)
        sst(i, j) = sst(i, j) + (dt * q) / heat_capacity
        sss(i, j) = sss(i, j) - ((dt * fw) * sss(i, j)) / mass
        u(i, j) = u(i, j) + dt * ((a * taux(i, j)) / mass - (u(i, j) - u_bg(i, j)) / damping_time)
        v(i, j) = v(i, j) + dt * ((a * tauy(i, j)) / mass - (v(i, j) - v_bg(i, j)) / damping_time)
        heat_from_ice = heat_from_ice + (q_ice * area(i, j)) * dt
        water_from_ice = water_from_ice + (fw * area(i, j)) * dt
      end do
    end do
  end do

  ice_area = 0.0d0
  do j = 1, ny
    do i = 1, nx
      ice_area = ice_area + ifrac(i, j) * area(i, j)
    end do
  end do
  call check(floes_get_current_time(h, t))
  write (*, '(A,I0,A,ES12.5,A,ES12.5,A,ES12.5,A,ES12.5)') 'floes_couple_f90: ', nsteps, &
       ' coupling steps to t = ', t, ' s; ice area (km2) ', ice_area * 1.0d-6, &
       ', heat from ice (J) ', heat_from_ice, ', fresh water from ice (kg) ', water_from_ice

  if (len_trim(result_file) > 0) then
    open (newunit=unit, file=trim(result_file), status='replace', action='write')
    do k = 1, size(exports)
      call check(floes_get_value(h, trim(exports(k)), work))
      call write_bits(unit, trim(exports(k)), work)
    end do
    call write_bits(unit, 'sst', sst)
    call write_bits(unit, 'sss', sss)
    call write_bits(unit, 'u', u)
    call write_bits(unit, 'v', v)
    call write_bits(unit, 'heat_from_ice', reshape([heat_from_ice], [1, 1]))
    call write_bits(unit, 'water_from_ice', reshape([water_from_ice], [1, 1]))
    close (unit)
  end if

  call check(floes_finalize(h))
  call floes_destroy(h)

contains

  ! Stop with floes' message on any error.
  subroutine check(ierr)
    integer, intent(in) :: ierr
    if (ierr /= FLOES_OK) then
      write (error_unit, '(A,I0,A,A)') 'floes_couple_f90: error ', ierr, ': ', floes_last_error(h)
      error stop 1
    end if
  end subroutine

  ! The lines of write_bits in slab_ocean.hpp: "name index sign hex", the sign bit apart and
  ! the other 63 bits as 16 hex digits.
  subroutine write_bits(unit, name, values)
    integer, intent(in) :: unit
    character(len=*), intent(in) :: name
    real(c_double), intent(in) :: values(:, :)
    integer :: i, j, k, sign
    integer(int64) :: bits
    k = 0
    do j = 1, size(values, 2)
      do i = 1, size(values, 1)
        k = k + 1
        bits = transfer(values(i, j), bits)
        sign = 0
        if (bits < 0) sign = 1
        bits = ibclr(bits, 63)
        write (unit, '(A,1X,I0,1X,I0,1X,Z16.16)') name, k, sign, bits
      end do
    end do
  end subroutine

end program couple_slab_ocean
