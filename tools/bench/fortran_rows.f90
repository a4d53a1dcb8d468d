! A Fortran renderer's specular loop, for tools/bench/frontends_bench.cpp:
! built by flang with and without the plugin (-fast-specular), its symbol
! renamed per build.
subroutine row(n, x, s, y) bind(C, name="fortran_row")
  use iso_c_binding
  integer(c_int), value :: n
  real(c_float), value :: s
  real(c_float), intent(in) :: x(n)
  real(c_float), intent(out) :: y(n)
  integer :: i
  do i = 1, n
    y(i) = max(0.0, min(1.0, x(i)))**s
  end do
end subroutine
