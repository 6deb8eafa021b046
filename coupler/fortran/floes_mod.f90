! floes_mod: the Fortran interface of floes, over the C interface (floes.h) with
! iso_c_binding. The handle is a type(c_ptr) from floes_create(); every function returns an
! integer error code, FLOES_OK (0) on success, and floes_last_error(h) then gives the message.
!
! Variables are cell-centred real(c_double) values on grid 0, nx * ny of them; an array
! dimensioned (nx, ny) has the model's layout (C index j * nx + i is Fortran (i+1, j+1)), so
! floes_get_value / floes_set_value / floes_get_value_ptr accept rank-1 arrays of nx * ny
! values or rank-2 arrays (nx, ny). Index arguments (floes_get_*_var_name,
! floes_*_value_at_indices) are 1-based here. Grid shape, spacing and origin keep the BMI
! order (y, x): shape = [ny, nx].
!
!   use floes_mod
!   type(c_ptr) :: h
!   h = floes_create()
!   if (floes_initialize(h, 'scene.yaml') /= FLOES_OK) print *, floes_last_error(h)
!   ierr = floes_set_value(h, 'So_t', sst)      ! sst(nx, ny), K
!   ierr = floes_update(h)
!   ierr = floes_get_value(h, 'Fioi_melth', melth)
!   ierr = floes_finalize(h); call floes_destroy(h)
module floes_mod
  use, intrinsic :: iso_c_binding
  implicit none
  private

  integer, parameter, public :: FLOES_OK = 0, FLOES_ERROR = 1, FLOES_ECONFIG = 2, &
       FLOES_EINPUT = 3, FLOES_EINSTABILITY = 4, FLOES_EARGUMENT = 5, FLOES_ESTATE = 6, &
       FLOES_EINTERNAL = 7
  integer, parameter, public :: FLOES_MAX_NAME = 256

  public :: floes_create, floes_destroy, floes_last_error
  public :: floes_initialize, floes_update, floes_update_until, floes_finalize
  public :: floes_get_component_name, floes_get_input_item_count, floes_get_output_item_count
  public :: floes_get_input_var_name, floes_get_output_var_name
  public :: floes_get_var_grid, floes_get_var_type, floes_get_var_units, floes_get_var_itemsize
  public :: floes_get_var_nbytes, floes_get_var_location
  public :: floes_get_current_time, floes_get_start_time, floes_get_end_time
  public :: floes_get_time_units, floes_get_time_step
  public :: floes_get_value, floes_get_value_ptr, floes_get_value_at_indices
  public :: floes_set_value, floes_set_value_at_indices
  public :: floes_get_grid_rank, floes_get_grid_size, floes_get_grid_type, floes_get_grid_shape
  public :: floes_get_grid_spacing, floes_get_grid_origin, floes_get_grid_x, floes_get_grid_y
  public :: floes_get_grid_node_count, floes_get_grid_cell_area, floes_get_grid_mask

  interface floes_get_value
    module procedure get_value_1d, get_value_2d
  end interface
  interface floes_set_value
    module procedure set_value_1d, set_value_2d
  end interface
  interface floes_get_value_ptr
    module procedure get_value_ptr_1d, get_value_ptr_2d
  end interface

  ! ---- The C functions (floes.h) ----------------------------------------------------------
  interface
    function c_create() bind(c, name='floes_create')
      import :: c_ptr
      type(c_ptr) :: c_create
    end function
    subroutine c_destroy(h) bind(c, name='floes_destroy')
      import :: c_ptr
      type(c_ptr), value :: h
    end subroutine
    function c_last_error(h) bind(c, name='floes_last_error')
      import :: c_ptr
      type(c_ptr), value :: h
      type(c_ptr) :: c_last_error
    end function
    function c_set_error(h, code, message) bind(c, name='floes_set_error')
      import :: c_ptr, c_int, c_char
      type(c_ptr), value :: h
      integer(c_int), value :: code
      character(kind=c_char), intent(in) :: message(*)
      integer(c_int) :: c_set_error
    end function
    function c_initialize(h, path) bind(c, name='floes_initialize')
      import :: c_ptr, c_int, c_char
      type(c_ptr), value :: h
      character(kind=c_char), intent(in) :: path(*)
      integer(c_int) :: c_initialize
    end function
    function c_update(h) bind(c, name='floes_update')
      import :: c_ptr, c_int
      type(c_ptr), value :: h
      integer(c_int) :: c_update
    end function
    function c_update_until(h, t) bind(c, name='floes_update_until')
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: h
      real(c_double), value :: t
      integer(c_int) :: c_update_until
    end function
    function c_finalize(h) bind(c, name='floes_finalize')
      import :: c_ptr, c_int
      type(c_ptr), value :: h
      integer(c_int) :: c_finalize
    end function
    ! int f(floes_t*, char* buf, int len)
    function c_get_component_name(h, buf, len) bind(c, name='floes_get_component_name')
      import :: c_ptr, c_int, c_char
      type(c_ptr), value :: h
      character(kind=c_char), intent(out) :: buf(*)
      integer(c_int), value :: len
      integer(c_int) :: c_get_component_name
    end function
    function c_get_time_units(h, buf, len) bind(c, name='floes_get_time_units')
      import :: c_ptr, c_int, c_char
      type(c_ptr), value :: h
      character(kind=c_char), intent(out) :: buf(*)
      integer(c_int), value :: len
      integer(c_int) :: c_get_time_units
    end function
    ! int f(floes_t*, int* n)
    function c_get_input_item_count(h, n) bind(c, name='floes_get_input_item_count')
      import :: c_ptr, c_int
      type(c_ptr), value :: h
      integer(c_int), intent(out) :: n
      integer(c_int) :: c_get_input_item_count
    end function
    function c_get_output_item_count(h, n) bind(c, name='floes_get_output_item_count')
      import :: c_ptr, c_int
      type(c_ptr), value :: h
      integer(c_int), intent(out) :: n
      integer(c_int) :: c_get_output_item_count
    end function
    ! int f(floes_t*, int index, char* buf, int len)
    function c_get_input_var_name(h, k, buf, len) bind(c, name='floes_get_input_var_name')
      import :: c_ptr, c_int, c_char
      type(c_ptr), value :: h
      integer(c_int), value :: k, len
      character(kind=c_char), intent(out) :: buf(*)
      integer(c_int) :: c_get_input_var_name
    end function
    function c_get_output_var_name(h, k, buf, len) bind(c, name='floes_get_output_var_name')
      import :: c_ptr, c_int, c_char
      type(c_ptr), value :: h
      integer(c_int), value :: k, len
      character(kind=c_char), intent(out) :: buf(*)
      integer(c_int) :: c_get_output_var_name
    end function
    ! int f(floes_t*, const char* name, int* n)
    function c_get_var_grid(h, name, n) bind(c, name='floes_get_var_grid')
      import :: c_ptr, c_int, c_char
      type(c_ptr), value :: h
      character(kind=c_char), intent(in) :: name(*)
      integer(c_int), intent(out) :: n
      integer(c_int) :: c_get_var_grid
    end function
    function c_get_var_itemsize(h, name, n) bind(c, name='floes_get_var_itemsize')
      import :: c_ptr, c_int, c_char
      type(c_ptr), value :: h
      character(kind=c_char), intent(in) :: name(*)
      integer(c_int), intent(out) :: n
      integer(c_int) :: c_get_var_itemsize
    end function
    function c_get_var_nbytes(h, name, n) bind(c, name='floes_get_var_nbytes')
      import :: c_ptr, c_int, c_char
      type(c_ptr), value :: h
      character(kind=c_char), intent(in) :: name(*)
      integer(c_int), intent(out) :: n
      integer(c_int) :: c_get_var_nbytes
    end function
    ! int f(floes_t*, const char* name, char* buf, int len)
    function c_get_var_type(h, name, buf, len) bind(c, name='floes_get_var_type')
      import :: c_ptr, c_int, c_char
      type(c_ptr), value :: h
      character(kind=c_char), intent(in) :: name(*)
      character(kind=c_char), intent(out) :: buf(*)
      integer(c_int), value :: len
      integer(c_int) :: c_get_var_type
    end function
    function c_get_var_units(h, name, buf, len) bind(c, name='floes_get_var_units')
      import :: c_ptr, c_int, c_char
      type(c_ptr), value :: h
      character(kind=c_char), intent(in) :: name(*)
      character(kind=c_char), intent(out) :: buf(*)
      integer(c_int), value :: len
      integer(c_int) :: c_get_var_units
    end function
    function c_get_var_location(h, name, buf, len) bind(c, name='floes_get_var_location')
      import :: c_ptr, c_int, c_char
      type(c_ptr), value :: h
      character(kind=c_char), intent(in) :: name(*)
      character(kind=c_char), intent(out) :: buf(*)
      integer(c_int), value :: len
      integer(c_int) :: c_get_var_location
    end function
    ! int f(floes_t*, double* t)
    function c_get_current_time(h, t) bind(c, name='floes_get_current_time')
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: h
      real(c_double), intent(out) :: t
      integer(c_int) :: c_get_current_time
    end function
    function c_get_start_time(h, t) bind(c, name='floes_get_start_time')
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: h
      real(c_double), intent(out) :: t
      integer(c_int) :: c_get_start_time
    end function
    function c_get_end_time(h, t) bind(c, name='floes_get_end_time')
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: h
      real(c_double), intent(out) :: t
      integer(c_int) :: c_get_end_time
    end function
    function c_get_time_step(h, t) bind(c, name='floes_get_time_step')
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: h
      real(c_double), intent(out) :: t
      integer(c_int) :: c_get_time_step
    end function
    ! values
    function c_get_value(h, name, dest) bind(c, name='floes_get_value')
      import :: c_ptr, c_int, c_char, c_double
      type(c_ptr), value :: h
      character(kind=c_char), intent(in) :: name(*)
      real(c_double), intent(inout) :: dest(*)
      integer(c_int) :: c_get_value
    end function
    function c_get_value_ptr(h, name, p) bind(c, name='floes_get_value_ptr')
      import :: c_ptr, c_int, c_char
      type(c_ptr), value :: h
      character(kind=c_char), intent(in) :: name(*)
      type(c_ptr), intent(out) :: p
      integer(c_int) :: c_get_value_ptr
    end function
    function c_get_value_at_indices(h, name, dest, inds, n) &
         bind(c, name='floes_get_value_at_indices')
      import :: c_ptr, c_int, c_char, c_double
      type(c_ptr), value :: h
      character(kind=c_char), intent(in) :: name(*)
      real(c_double), intent(inout) :: dest(*)
      integer(c_int), intent(in) :: inds(*)
      integer(c_int), value :: n
      integer(c_int) :: c_get_value_at_indices
    end function
    function c_set_value(h, name, src) bind(c, name='floes_set_value')
      import :: c_ptr, c_int, c_char, c_double
      type(c_ptr), value :: h
      character(kind=c_char), intent(in) :: name(*)
      real(c_double), intent(in) :: src(*)
      integer(c_int) :: c_set_value
    end function
    function c_set_value_at_indices(h, name, inds, n, src) &
         bind(c, name='floes_set_value_at_indices')
      import :: c_ptr, c_int, c_char, c_double
      type(c_ptr), value :: h
      character(kind=c_char), intent(in) :: name(*)
      integer(c_int), intent(in) :: inds(*)
      integer(c_int), value :: n
      real(c_double), intent(in) :: src(*)
      integer(c_int) :: c_set_value_at_indices
    end function
    ! grid
    function c_get_grid_int(h, grid, n) bind(c, name='floes_get_grid_rank')
      import :: c_ptr, c_int
      type(c_ptr), value :: h
      integer(c_int), value :: grid
      integer(c_int), intent(out) :: n
      integer(c_int) :: c_get_grid_int
    end function
    function c_get_grid_size(h, grid, n) bind(c, name='floes_get_grid_size')
      import :: c_ptr, c_int
      type(c_ptr), value :: h
      integer(c_int), value :: grid
      integer(c_int), intent(out) :: n
      integer(c_int) :: c_get_grid_size
    end function
    function c_get_grid_node_count(h, grid, n) bind(c, name='floes_get_grid_node_count')
      import :: c_ptr, c_int
      type(c_ptr), value :: h
      integer(c_int), value :: grid
      integer(c_int), intent(out) :: n
      integer(c_int) :: c_get_grid_node_count
    end function
    function c_get_grid_type(h, grid, buf, len) bind(c, name='floes_get_grid_type')
      import :: c_ptr, c_int, c_char
      type(c_ptr), value :: h
      integer(c_int), value :: grid, len
      character(kind=c_char), intent(out) :: buf(*)
      integer(c_int) :: c_get_grid_type
    end function
    function c_get_grid_shape(h, grid, shape) bind(c, name='floes_get_grid_shape')
      import :: c_ptr, c_int
      type(c_ptr), value :: h
      integer(c_int), value :: grid
      integer(c_int), intent(inout) :: shape(*)
      integer(c_int) :: c_get_grid_shape
    end function
    function c_get_grid_mask(h, grid, mask) bind(c, name='floes_get_grid_mask')
      import :: c_ptr, c_int
      type(c_ptr), value :: h
      integer(c_int), value :: grid
      integer(c_int), intent(inout) :: mask(*)
      integer(c_int) :: c_get_grid_mask
    end function
    function c_get_grid_spacing(h, grid, v) bind(c, name='floes_get_grid_spacing')
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: h
      integer(c_int), value :: grid
      real(c_double), intent(inout) :: v(*)
      integer(c_int) :: c_get_grid_spacing
    end function
    function c_get_grid_origin(h, grid, v) bind(c, name='floes_get_grid_origin')
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: h
      integer(c_int), value :: grid
      real(c_double), intent(inout) :: v(*)
      integer(c_int) :: c_get_grid_origin
    end function
    function c_get_grid_x(h, grid, v) bind(c, name='floes_get_grid_x')
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: h
      integer(c_int), value :: grid
      real(c_double), intent(inout) :: v(*)
      integer(c_int) :: c_get_grid_x
    end function
    function c_get_grid_y(h, grid, v) bind(c, name='floes_get_grid_y')
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: h
      integer(c_int), value :: grid
      real(c_double), intent(inout) :: v(*)
      integer(c_int) :: c_get_grid_y
    end function
    function c_get_grid_cell_area(h, grid, v) bind(c, name='floes_get_grid_cell_area')
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: h
      integer(c_int), value :: grid
      real(c_double), intent(inout) :: v(*)
      integer(c_int) :: c_get_grid_cell_area
    end function
    function c_strlen(s) bind(c, name='strlen')
      import :: c_ptr, c_size_t
      type(c_ptr), value :: s
      integer(c_size_t) :: c_strlen
    end function
  end interface

contains

  ! ---- Helpers ----------------------------------------------------------------------------

  ! A Fortran string as a NUL-terminated C string (trailing blanks removed).
  pure function c_string(s) result(c)
    character(len=*), intent(in) :: s
    character(kind=c_char, len=len_trim(s) + 1) :: c
    c = trim(s) // c_null_char
  end function

  ! Copy a NUL-terminated C buffer into a blank-padded Fortran string; fails (code returned)
  ! when out is too short.
  function from_buffer(h, buf, out, what) result(ierr)
    type(c_ptr), intent(in) :: h
    character(kind=c_char), intent(in) :: buf(:)
    character(len=*), intent(out) :: out
    character(len=*), intent(in) :: what
    integer :: ierr, n, k
    n = 0
    do while (n < size(buf))
      if (buf(n + 1) == c_null_char) exit
      n = n + 1
    end do
    out = ''
    if (n > len(out)) then
      ierr = fail(h, FLOES_EARGUMENT, 'floes_mod ' // what // ': the character argument of length ' &
           // itoa(len(out)) // ' is too short for a value of ' // itoa(n) // ' characters')
      return
    end if
    do k = 1, n
      out(k:k) = buf(k)
    end do
    ierr = FLOES_OK
  end function

  function fail(h, code, message) result(ierr)
    type(c_ptr), intent(in) :: h
    integer, intent(in) :: code
    character(len=*), intent(in) :: message
    integer :: ierr
    ierr = c_set_error(h, int(code, c_int), c_string(message))
  end function

  pure function itoa(i) result(s)
    integer, intent(in) :: i
    character(len=:), allocatable :: s
    character(len=24) :: buf
    write (buf, '(I0)') i
    s = trim(buf)
  end function

  ! Fails unless an array of n values can hold the variable `name` (grid size values).
  function check_count(h, name, n, what) result(ierr)
    type(c_ptr), intent(in) :: h
    character(len=*), intent(in) :: name, what
    integer, intent(in) :: n
    integer :: ierr
    integer(c_int) :: nbytes, itemsize
    ierr = c_get_var_nbytes(h, c_string(name), nbytes)
    if (ierr /= FLOES_OK) return
    ierr = c_get_var_itemsize(h, c_string(name), itemsize)
    if (ierr /= FLOES_OK) return
    if (n /= nbytes / itemsize) then
      ierr = fail(h, FLOES_EARGUMENT, 'floes_mod ' // what // "('" // trim(name) // &
           "'): the array has " // itoa(n) // ' elements; the variable has ' // &
           itoa(int(nbytes / itemsize)) // ' (nx * ny)')
    end if
  end function

  ! ---- Handle -----------------------------------------------------------------------------

  function floes_create() result(h)
    type(c_ptr) :: h
    h = c_create()
  end function

  subroutine floes_destroy(h)
    type(c_ptr), intent(inout) :: h
    call c_destroy(h)
    h = c_null_ptr
  end subroutine

  function floes_last_error(h) result(msg)
    type(c_ptr), intent(in) :: h
    character(len=:), allocatable :: msg
    type(c_ptr) :: p
    character(kind=c_char), pointer :: chars(:)
    integer :: n, k
    p = c_last_error(h)
    n = int(c_strlen(p))
    call c_f_pointer(p, chars, [n])
    allocate (character(len=n) :: msg)
    do k = 1, n
      msg(k:k) = chars(k)
    end do
  end function

  ! ---- Initialize, run, finalize ----------------------------------------------------------

  integer function floes_initialize(h, config_file)
    type(c_ptr), intent(in) :: h
    character(len=*), intent(in) :: config_file
    floes_initialize = c_initialize(h, c_string(config_file))
  end function

  integer function floes_update(h)
    type(c_ptr), intent(in) :: h
    floes_update = c_update(h)
  end function

  integer function floes_update_until(h, time)
    type(c_ptr), intent(in) :: h
    real(c_double), intent(in) :: time
    floes_update_until = c_update_until(h, time)
  end function

  integer function floes_finalize(h)
    type(c_ptr), intent(in) :: h
    floes_finalize = c_finalize(h)
  end function

  ! ---- Model and variable information -----------------------------------------------------

  integer function floes_get_component_name(h, name)
    type(c_ptr), intent(in) :: h
    character(len=*), intent(out) :: name
    character(kind=c_char) :: buf(FLOES_MAX_NAME)
    floes_get_component_name = c_get_component_name(h, buf, FLOES_MAX_NAME)
    if (floes_get_component_name == FLOES_OK) &
         floes_get_component_name = from_buffer(h, buf, name, 'floes_get_component_name')
  end function

  integer function floes_get_input_item_count(h, count)
    type(c_ptr), intent(in) :: h
    integer, intent(out) :: count
    integer(c_int) :: n
    floes_get_input_item_count = c_get_input_item_count(h, n)
    count = n
  end function

  integer function floes_get_output_item_count(h, count)
    type(c_ptr), intent(in) :: h
    integer, intent(out) :: count
    integer(c_int) :: n
    floes_get_output_item_count = c_get_output_item_count(h, n)
    count = n
  end function

  !> The k-th input variable name, k = 1 .. floes_get_input_item_count.
  integer function floes_get_input_var_name(h, k, name)
    type(c_ptr), intent(in) :: h
    integer, intent(in) :: k
    character(len=*), intent(out) :: name
    character(kind=c_char) :: buf(FLOES_MAX_NAME)
    floes_get_input_var_name = c_get_input_var_name(h, int(k - 1, c_int), buf, FLOES_MAX_NAME)
    if (floes_get_input_var_name == FLOES_OK) &
         floes_get_input_var_name = from_buffer(h, buf, name, 'floes_get_input_var_name')
  end function

  !> The k-th output variable name, k = 1 .. floes_get_output_item_count.
  integer function floes_get_output_var_name(h, k, name)
    type(c_ptr), intent(in) :: h
    integer, intent(in) :: k
    character(len=*), intent(out) :: name
    character(kind=c_char) :: buf(FLOES_MAX_NAME)
    floes_get_output_var_name = c_get_output_var_name(h, int(k - 1, c_int), buf, FLOES_MAX_NAME)
    if (floes_get_output_var_name == FLOES_OK) &
         floes_get_output_var_name = from_buffer(h, buf, name, 'floes_get_output_var_name')
  end function

  integer function floes_get_var_grid(h, name, grid)
    type(c_ptr), intent(in) :: h
    character(len=*), intent(in) :: name
    integer, intent(out) :: grid
    integer(c_int) :: g
    floes_get_var_grid = c_get_var_grid(h, c_string(name), g)
    grid = g
  end function

  integer function floes_get_var_itemsize(h, name, size)
    type(c_ptr), intent(in) :: h
    character(len=*), intent(in) :: name
    integer, intent(out) :: size
    integer(c_int) :: n
    floes_get_var_itemsize = c_get_var_itemsize(h, c_string(name), n)
    size = n
  end function

  integer function floes_get_var_nbytes(h, name, nbytes)
    type(c_ptr), intent(in) :: h
    character(len=*), intent(in) :: name
    integer, intent(out) :: nbytes
    integer(c_int) :: n
    floes_get_var_nbytes = c_get_var_nbytes(h, c_string(name), n)
    nbytes = n
  end function

  integer function floes_get_var_type(h, name, type)
    type(c_ptr), intent(in) :: h
    character(len=*), intent(in) :: name
    character(len=*), intent(out) :: type
    character(kind=c_char) :: buf(FLOES_MAX_NAME)
    floes_get_var_type = c_get_var_type(h, c_string(name), buf, FLOES_MAX_NAME)
    if (floes_get_var_type == FLOES_OK) &
         floes_get_var_type = from_buffer(h, buf, type, 'floes_get_var_type')
  end function

  integer function floes_get_var_units(h, name, units)
    type(c_ptr), intent(in) :: h
    character(len=*), intent(in) :: name
    character(len=*), intent(out) :: units
    character(kind=c_char) :: buf(FLOES_MAX_NAME)
    floes_get_var_units = c_get_var_units(h, c_string(name), buf, FLOES_MAX_NAME)
    if (floes_get_var_units == FLOES_OK) &
         floes_get_var_units = from_buffer(h, buf, units, 'floes_get_var_units')
  end function

  integer function floes_get_var_location(h, name, location)
    type(c_ptr), intent(in) :: h
    character(len=*), intent(in) :: name
    character(len=*), intent(out) :: location
    character(kind=c_char) :: buf(FLOES_MAX_NAME)
    floes_get_var_location = c_get_var_location(h, c_string(name), buf, FLOES_MAX_NAME)
    if (floes_get_var_location == FLOES_OK) &
         floes_get_var_location = from_buffer(h, buf, location, 'floes_get_var_location')
  end function

  ! ---- Time -------------------------------------------------------------------------------

  integer function floes_get_current_time(h, time)
    type(c_ptr), intent(in) :: h
    real(c_double), intent(out) :: time
    floes_get_current_time = c_get_current_time(h, time)
  end function

  integer function floes_get_start_time(h, time)
    type(c_ptr), intent(in) :: h
    real(c_double), intent(out) :: time
    floes_get_start_time = c_get_start_time(h, time)
  end function

  integer function floes_get_end_time(h, time)
    type(c_ptr), intent(in) :: h
    real(c_double), intent(out) :: time
    floes_get_end_time = c_get_end_time(h, time)
  end function

  integer function floes_get_time_step(h, dt)
    type(c_ptr), intent(in) :: h
    real(c_double), intent(out) :: dt
    floes_get_time_step = c_get_time_step(h, dt)
  end function

  integer function floes_get_time_units(h, units)
    type(c_ptr), intent(in) :: h
    character(len=*), intent(out) :: units
    character(kind=c_char) :: buf(FLOES_MAX_NAME)
    floes_get_time_units = c_get_time_units(h, buf, FLOES_MAX_NAME)
    if (floes_get_time_units == FLOES_OK) &
         floes_get_time_units = from_buffer(h, buf, units, 'floes_get_time_units')
  end function

  ! ---- Values -----------------------------------------------------------------------------

  integer function get_value_1d(h, name, dest) result(ierr)
    type(c_ptr), intent(in) :: h
    character(len=*), intent(in) :: name
    real(c_double), intent(inout), contiguous :: dest(:)
    ierr = check_count(h, name, size(dest), 'floes_get_value')
    if (ierr == FLOES_OK) ierr = c_get_value(h, c_string(name), dest)
  end function

  integer function get_value_2d(h, name, dest) result(ierr)
    type(c_ptr), intent(in) :: h
    character(len=*), intent(in) :: name
    real(c_double), intent(inout), contiguous :: dest(:, :)
    ierr = check_count(h, name, size(dest), 'floes_get_value')
    if (ierr == FLOES_OK) ierr = c_get_value(h, c_string(name), dest)
  end function

  integer function set_value_1d(h, name, src) result(ierr)
    type(c_ptr), intent(in) :: h
    character(len=*), intent(in) :: name
    real(c_double), intent(in), contiguous :: src(:)
    ierr = check_count(h, name, size(src), 'floes_set_value')
    if (ierr == FLOES_OK) ierr = c_set_value(h, c_string(name), src)
  end function

  integer function set_value_2d(h, name, src) result(ierr)
    type(c_ptr), intent(in) :: h
    character(len=*), intent(in) :: name
    real(c_double), intent(in), contiguous :: src(:, :)
    ierr = check_count(h, name, size(src), 'floes_set_value')
    if (ierr == FLOES_OK) ierr = c_set_value(h, c_string(name), src)
  end function

  !> ptr => the model's storage of `name` (nx * ny values), valid until floes_finalize.
  integer function get_value_ptr_1d(h, name, ptr) result(ierr)
    type(c_ptr), intent(in) :: h
    character(len=*), intent(in) :: name
    real(c_double), pointer, intent(out) :: ptr(:)
    type(c_ptr) :: p
    integer(c_int) :: n
    nullify (ptr)
    ierr = c_get_grid_size(h, 0_c_int, n)
    if (ierr /= FLOES_OK) return
    ierr = c_get_value_ptr(h, c_string(name), p)
    if (ierr == FLOES_OK) call c_f_pointer(p, ptr, [n])
  end function

  !> ptr => the model's storage of `name` viewed as (nx, ny), valid until floes_finalize.
  integer function get_value_ptr_2d(h, name, ptr) result(ierr)
    type(c_ptr), intent(in) :: h
    character(len=*), intent(in) :: name
    real(c_double), pointer, intent(out) :: ptr(:, :)
    type(c_ptr) :: p
    integer(c_int) :: shape(2)
    nullify (ptr)
    ierr = c_get_grid_shape(h, 0_c_int, shape)
    if (ierr /= FLOES_OK) return
    ierr = c_get_value_ptr(h, c_string(name), p)
    if (ierr == FLOES_OK) call c_f_pointer(p, ptr, [shape(2), shape(1)])
  end function

  !> dest(k) = value(inds(k)), 1-based indices into the nx * ny values.
  integer function floes_get_value_at_indices(h, name, dest, inds) result(ierr)
    type(c_ptr), intent(in) :: h
    character(len=*), intent(in) :: name
    real(c_double), intent(inout), contiguous :: dest(:)
    integer, intent(in) :: inds(:)
    integer(c_int) :: c_inds(size(inds))
    if (size(dest) < size(inds)) then
      ierr = fail(h, FLOES_EARGUMENT, 'floes_mod floes_get_value_at_indices: dest has ' // &
           itoa(size(dest)) // ' elements, fewer than the ' // itoa(size(inds)) // ' indices')
      return
    end if
    c_inds = int(inds - 1, c_int)
    ierr = c_get_value_at_indices(h, c_string(name), dest, c_inds, int(size(inds), c_int))
  end function

  !> value(inds(k)) = src(k), 1-based indices into the nx * ny values.
  integer function floes_set_value_at_indices(h, name, inds, src) result(ierr)
    type(c_ptr), intent(in) :: h
    character(len=*), intent(in) :: name
    integer, intent(in) :: inds(:)
    real(c_double), intent(in), contiguous :: src(:)
    integer(c_int) :: c_inds(size(inds))
    if (size(src) < size(inds)) then
      ierr = fail(h, FLOES_EARGUMENT, 'floes_mod floes_set_value_at_indices: src has ' // &
           itoa(size(src)) // ' elements, fewer than the ' // itoa(size(inds)) // ' indices')
      return
    end if
    c_inds = int(inds - 1, c_int)
    ierr = c_set_value_at_indices(h, c_string(name), c_inds, int(size(inds), c_int), src)
  end function

  ! ---- Grid -------------------------------------------------------------------------------

  integer function floes_get_grid_rank(h, grid, rank)
    type(c_ptr), intent(in) :: h
    integer, intent(in) :: grid
    integer, intent(out) :: rank
    integer(c_int) :: n
    floes_get_grid_rank = c_get_grid_int(h, int(grid, c_int), n)
    rank = n
  end function

  integer function floes_get_grid_size(h, grid, size)
    type(c_ptr), intent(in) :: h
    integer, intent(in) :: grid
    integer, intent(out) :: size
    integer(c_int) :: n
    floes_get_grid_size = c_get_grid_size(h, int(grid, c_int), n)
    size = n
  end function

  integer function floes_get_grid_node_count(h, grid, count)
    type(c_ptr), intent(in) :: h
    integer, intent(in) :: grid
    integer, intent(out) :: count
    integer(c_int) :: n
    floes_get_grid_node_count = c_get_grid_node_count(h, int(grid, c_int), n)
    count = n
  end function

  integer function floes_get_grid_type(h, grid, type)
    type(c_ptr), intent(in) :: h
    integer, intent(in) :: grid
    character(len=*), intent(out) :: type
    character(kind=c_char) :: buf(FLOES_MAX_NAME)
    floes_get_grid_type = c_get_grid_type(h, int(grid, c_int), buf, FLOES_MAX_NAME)
    if (floes_get_grid_type == FLOES_OK) &
         floes_get_grid_type = from_buffer(h, buf, type, 'floes_get_grid_type')
  end function

  !> shape = [ny, nx] (BMI order).
  integer function floes_get_grid_shape(h, grid, shape)
    type(c_ptr), intent(in) :: h
    integer, intent(in) :: grid
    integer, intent(out) :: shape(2)
    integer(c_int) :: s(2)
    floes_get_grid_shape = c_get_grid_shape(h, int(grid, c_int), s)
    shape = s
  end function

  !> spacing = [dy, dx], m (uniform_rectilinear grids).
  integer function floes_get_grid_spacing(h, grid, spacing)
    type(c_ptr), intent(in) :: h
    integer, intent(in) :: grid
    real(c_double), intent(out) :: spacing(2)
    floes_get_grid_spacing = c_get_grid_spacing(h, int(grid, c_int), spacing)
  end function

  !> origin = [y, x] of the first cell centre, m (uniform_rectilinear grids).
  integer function floes_get_grid_origin(h, grid, origin)
    type(c_ptr), intent(in) :: h
    integer, intent(in) :: grid
    real(c_double), intent(out) :: origin(2)
    floes_get_grid_origin = c_get_grid_origin(h, int(grid, c_int), origin)
  end function

  !> x(1:nx): cell-centre x, m.
  integer function floes_get_grid_x(h, grid, x) result(ierr)
    type(c_ptr), intent(in) :: h
    integer, intent(in) :: grid
    real(c_double), intent(inout), contiguous :: x(:)
    integer :: shape(2)
    ierr = floes_get_grid_shape(h, grid, shape)
    if (ierr /= FLOES_OK) return
    if (size(x) /= shape(2)) then
      ierr = fail(h, FLOES_EARGUMENT, 'floes_mod floes_get_grid_x: x has ' // itoa(size(x)) // &
           ' elements; the grid has nx = ' // itoa(shape(2)))
      return
    end if
    ierr = c_get_grid_x(h, int(grid, c_int), x)
  end function

  !> y(1:ny): cell-centre y, m.
  integer function floes_get_grid_y(h, grid, y) result(ierr)
    type(c_ptr), intent(in) :: h
    integer, intent(in) :: grid
    real(c_double), intent(inout), contiguous :: y(:)
    integer :: shape(2)
    ierr = floes_get_grid_shape(h, grid, shape)
    if (ierr /= FLOES_OK) return
    if (size(y) /= shape(1)) then
      ierr = fail(h, FLOES_EARGUMENT, 'floes_mod floes_get_grid_y: y has ' // itoa(size(y)) // &
           ' elements; the grid has ny = ' // itoa(shape(1)))
      return
    end if
    ierr = c_get_grid_y(h, int(grid, c_int), y)
  end function

  !> area(nx * ny or (nx, ny)): plane cell areas, m2 (floes extension).
  integer function floes_get_grid_cell_area(h, grid, area) result(ierr)
    type(c_ptr), intent(in) :: h
    integer, intent(in) :: grid
    real(c_double), intent(inout), contiguous :: area(:)
    integer(c_int) :: n
    ierr = c_get_grid_size(h, int(grid, c_int), n)
    if (ierr /= FLOES_OK) return
    if (size(area) /= n) then
      ierr = fail(h, FLOES_EARGUMENT, 'floes_mod floes_get_grid_cell_area: area has ' // &
           itoa(size(area)) // ' elements; the grid has ' // itoa(int(n)))
      return
    end if
    ierr = c_get_grid_cell_area(h, int(grid, c_int), area)
  end function

  !> mask(nx * ny): 1 ocean, 0 land (floes extension).
  integer function floes_get_grid_mask(h, grid, mask) result(ierr)
    type(c_ptr), intent(in) :: h
    integer, intent(in) :: grid
    integer, intent(out) :: mask(:)
    integer(c_int) :: n
    integer(c_int), allocatable :: m(:)
    ierr = c_get_grid_size(h, int(grid, c_int), n)
    if (ierr /= FLOES_OK) return
    if (size(mask) /= n) then
      ierr = fail(h, FLOES_EARGUMENT, 'floes_mod floes_get_grid_mask: mask has ' // &
           itoa(size(mask)) // ' elements; the grid has ' // itoa(int(n)))
      return
    end if
    allocate (m(n))
    ierr = c_get_grid_mask(h, int(grid, c_int), m)
    mask = m
  end function

end module floes_mod
