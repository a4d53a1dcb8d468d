! One specular term a call, built with the cost model off (on x86-64 it
! may leave a lone call to libm, by design): the scalar sequence's bits.
function shade_one(x, s) bind(C, name="fortran_shade_one")
  use iso_c_binding
  real(c_float), value :: x, s
  real(c_float) :: shade_one
  shade_one = max(0.0, min(1.0, x))**s
end function
