"""Generated numba kernels: DO NOT EDIT.

Generator: codegen/generate_mortar_facet3.py
Command: python -m codegen.generate_mortar_facet3
sympy: 1.14.0
Generator source hash: 7bde8300b1a2cbcc
"""

# fmt: off
import math  # noqa: F401

import numba
import numpy as np

@numba.njit(cache=True)
def area_vector_tri3(x, a, da):
    """Area vector of tri3 facets and its derivative w.r.t. the facet coordinates."""
    for i in range(x.shape[0]):
        x0 = x[i, 0]
        x1 = x[i, 1]
        x2 = x[i, 2]
        x3 = x[i, 3]
        x4 = x[i, 4]
        x5 = x[i, 5]
        x6 = x[i, 6]
        x7 = x[i, 7]
        x8 = x[i, 8]
        t0 = -x1 + x4
        t1 = -1/2*x2 + (1/2)*x8
        t2 = -x1 + x7
        t3 = -x2 + x5
        t4 = -x0 + x3
        t5 = -x0 + x6
        t6 = (1/2)*x5
        t7 = -1/2*x8
        t8 = t6 + t7
        t9 = (1/2)*x4
        t10 = -1/2*x7
        t11 = t10 + t9
        t12 = (1/2)*x2
        t13 = t12 + t7
        t14 = (1/2)*x1
        t15 = t10 + t14
        t16 = t12 - t6
        t17 = t14 - t9
        t18 = (1/2)*x3
        t19 = -1/2*x6
        t20 = t18 + t19
        t21 = (1/2)*x0
        t22 = t19 + t21
        t23 = -t18 + t21
        a[i, 0] = 0.0
        a[i, 1] = 0.0
        a[i, 2] = 0.0
        da[i, 0, 0] = 0.0
        da[i, 0, 1] = 0.0
        da[i, 0, 2] = 0.0
        da[i, 0, 3] = 0.0
        da[i, 0, 4] = 0.0
        da[i, 0, 5] = 0.0
        da[i, 0, 6] = 0.0
        da[i, 0, 7] = 0.0
        da[i, 0, 8] = 0.0
        da[i, 1, 0] = 0.0
        da[i, 1, 1] = 0.0
        da[i, 1, 2] = 0.0
        da[i, 1, 3] = 0.0
        da[i, 1, 4] = 0.0
        da[i, 1, 5] = 0.0
        da[i, 1, 6] = 0.0
        da[i, 1, 7] = 0.0
        da[i, 1, 8] = 0.0
        da[i, 2, 0] = 0.0
        da[i, 2, 1] = 0.0
        da[i, 2, 2] = 0.0
        da[i, 2, 3] = 0.0
        da[i, 2, 4] = 0.0
        da[i, 2, 5] = 0.0
        da[i, 2, 6] = 0.0
        da[i, 2, 7] = 0.0
        da[i, 2, 8] = 0.0
        a[i, 0] = t0*t1 - 1/2*t2*t3
        a[i, 1] = -t1*t4 + (1/2)*t3*t5
        a[i, 2] = -1/2*t0*t5 + (1/2)*t2*t4
        da[i, 0, 1] = t8
        da[i, 0, 2] = -t11
        da[i, 0, 4] = -t13
        da[i, 0, 5] = t15
        da[i, 0, 7] = t16
        da[i, 0, 8] = -t17
        da[i, 1, 0] = -t8
        da[i, 1, 2] = t20
        da[i, 1, 3] = t13
        da[i, 1, 5] = -t22
        da[i, 1, 6] = -t16
        da[i, 1, 8] = t23
        da[i, 2, 0] = t11
        da[i, 2, 1] = -t20
        da[i, 2, 3] = -t15
        da[i, 2, 4] = t22
        da[i, 2, 6] = t17
        da[i, 2, 7] = -t23


@numba.njit(cache=True)
def area_vector_quad4(x, a, da):
    """Area vector of quad4 facets and its derivative w.r.t. the facet coordinates."""
    for i in range(x.shape[0]):
        x0 = x[i, 0]
        x1 = x[i, 1]
        x2 = x[i, 2]
        x3 = x[i, 3]
        x4 = x[i, 4]
        x5 = x[i, 5]
        x6 = x[i, 6]
        x7 = x[i, 7]
        x8 = x[i, 8]
        x9 = x[i, 9]
        x10 = x[i, 10]
        x11 = x[i, 11]
        t0 = -x1 + x7
        t1 = (1/2)*x11 - 1/2*x5
        t2 = x10 - x4
        t3 = -x2 + x8
        t4 = -x0 + x6
        t5 = -x3 + x9
        t6 = (1/2)*x11 - 1/2*x5
        t7 = -t6
        t8 = (1/2)*x10 - 1/2*x4
        t9 = (1/2)*x2 - 1/2*x8
        t10 = -t9
        t11 = (1/2)*x1 - 1/2*x7
        t12 = -t8
        t13 = -t11
        t14 = (1/2)*x3 - 1/2*x9
        t15 = (1/2)*x0 - 1/2*x6
        t16 = -t15
        t17 = -t14
        a[i, 0] = 0.0
        a[i, 1] = 0.0
        a[i, 2] = 0.0
        da[i, 0, 0] = 0.0
        da[i, 0, 1] = 0.0
        da[i, 0, 2] = 0.0
        da[i, 0, 3] = 0.0
        da[i, 0, 4] = 0.0
        da[i, 0, 5] = 0.0
        da[i, 0, 6] = 0.0
        da[i, 0, 7] = 0.0
        da[i, 0, 8] = 0.0
        da[i, 0, 9] = 0.0
        da[i, 0, 10] = 0.0
        da[i, 0, 11] = 0.0
        da[i, 1, 0] = 0.0
        da[i, 1, 1] = 0.0
        da[i, 1, 2] = 0.0
        da[i, 1, 3] = 0.0
        da[i, 1, 4] = 0.0
        da[i, 1, 5] = 0.0
        da[i, 1, 6] = 0.0
        da[i, 1, 7] = 0.0
        da[i, 1, 8] = 0.0
        da[i, 1, 9] = 0.0
        da[i, 1, 10] = 0.0
        da[i, 1, 11] = 0.0
        da[i, 2, 0] = 0.0
        da[i, 2, 1] = 0.0
        da[i, 2, 2] = 0.0
        da[i, 2, 3] = 0.0
        da[i, 2, 4] = 0.0
        da[i, 2, 5] = 0.0
        da[i, 2, 6] = 0.0
        da[i, 2, 7] = 0.0
        da[i, 2, 8] = 0.0
        da[i, 2, 9] = 0.0
        da[i, 2, 10] = 0.0
        da[i, 2, 11] = 0.0
        a[i, 0] = t0*t1 - 1/2*t2*t3
        a[i, 1] = -t1*t4 + (1/2)*t3*t5
        a[i, 2] = -1/2*t0*t5 + (1/2)*t2*t4
        da[i, 0, 1] = t7
        da[i, 0, 2] = t8
        da[i, 0, 4] = t10
        da[i, 0, 5] = t11
        da[i, 0, 7] = t6
        da[i, 0, 8] = t12
        da[i, 0, 10] = t9
        da[i, 0, 11] = t13
        da[i, 1, 0] = t6
        da[i, 1, 2] = t14
        da[i, 1, 3] = t9
        da[i, 1, 5] = t16
        da[i, 1, 6] = t7
        da[i, 1, 8] = t17
        da[i, 1, 9] = t10
        da[i, 1, 11] = t15
        da[i, 2, 0] = t12
        da[i, 2, 1] = t17
        da[i, 2, 3] = t13
        da[i, 2, 4] = t15
        da[i, 2, 6] = t8
        da[i, 2, 7] = t14
        da[i, 2, 9] = t11
        da[i, 2, 10] = t16


@numba.njit(cache=True)
def shape_tri3(q, N, dN):
    """Shape functions N of tri3 at (xi, eta) and dN/d(xi, eta)."""
    xi = q[0]
    eta = q[1]
    N[0] = -eta - xi + 1
    N[1] = xi
    N[2] = eta
    dN[0, 0] = -1
    dN[0, 1] = -1
    dN[1, 0] = 1
    dN[1, 1] = 0
    dN[2, 0] = 0
    dN[2, 1] = 1


@numba.njit(cache=True)
def shape_quad4(q, N, dN):
    """Shape functions N of quad4 at (xi, eta) and dN/d(xi, eta)."""
    xi = q[0]
    eta = q[1]
    t0 = 1 - xi
    t1 = 1/4 - 1/4*eta
    t2 = xi + 1
    t3 = (1/4)*eta + 1/4
    t4 = (1/4)*eta
    t5 = t4 - 1/4
    t6 = (1/4)*xi
    t7 = t6 - 1/4
    t8 = t6 + 1/4
    t9 = t4 + 1/4
    N[0] = t0*t1
    N[1] = t1*t2
    N[2] = t2*t3
    N[3] = t0*t3
    dN[0, 0] = t5
    dN[0, 1] = t7
    dN[1, 0] = -t5
    dN[1, 1] = -t8
    dN[2, 0] = t9
    dN[2, 1] = t8
    dN[3, 0] = -t9
    dN[3, 1] = -t7


@numba.njit(cache=True)
def plane_tri3(x, c, dc):
    """Auxiliary plane of a tri3 slave facet: c = (x0, n0), centre and unit normal, and dc/d(facet coordinates)."""
    x0 = x[0]
    x1 = x[1]
    x2 = x[2]
    x3 = x[3]
    x4 = x[4]
    x5 = x[5]
    x6 = x[6]
    x7 = x[7]
    x8 = x[8]
    t0 = x1 - x4
    t1 = -t0
    t2 = -x8
    t3 = t2 + x2
    t4 = -t3
    t5 = -x7
    t6 = t5 + x1
    t7 = -t6
    t8 = x2 - x5
    t9 = -t8
    t10 = x0 - x3
    t11 = -t10
    t12 = -x6
    t13 = t12 + x0
    t14 = -t13
    t15 = t2 + x5
    t16 = t5 + x4
    t17 = t12 + x3
    v0 = t1*t4 - t7*t9
    t18 = v0**2
    v1 = -t11*t4 + t14*t9
    t19 = v1**2
    v2 = -t1*t14 + t11*t7
    t20 = v2**2
    dv0_1 = t15
    dv0_2 = -t16
    dv0_4 = t4
    dv0_5 = t6
    dv0_7 = t8
    dv0_8 = t1
    dv1_0 = -t15
    dv1_2 = t17
    dv1_3 = t3
    dv1_5 = t14
    dv1_6 = t9
    dv1_8 = t10
    dv2_0 = t16
    dv2_1 = -t17
    dv2_3 = t7
    dv2_4 = t13
    dv2_6 = t0
    dv2_7 = t11
    nv = math.sqrt(t18 + t19 + t20)
    t21 = 1/nv
    t22 = nv**(-3)
    t23 = t22*v0
    t24 = t23*v1
    t25 = t23*v2
    t26 = nv**(-2)
    t27 = t21*(-t18*t26 + 1)
    t28 = t22*v1*v2
    t29 = -t19*t26 + 1
    t30 = t21*t29
    t31 = -t20*t26 + 1
    dc[0, 1] = 0.0
    dc[0, 2] = 0.0
    dc[0, 4] = 0.0
    dc[0, 5] = 0.0
    dc[0, 7] = 0.0
    dc[0, 8] = 0.0
    dc[1, 0] = 0.0
    dc[1, 2] = 0.0
    dc[1, 3] = 0.0
    dc[1, 5] = 0.0
    dc[1, 6] = 0.0
    dc[1, 8] = 0.0
    dc[2, 0] = 0.0
    dc[2, 1] = 0.0
    dc[2, 3] = 0.0
    dc[2, 4] = 0.0
    dc[2, 6] = 0.0
    dc[2, 7] = 0.0
    c[0] = (1/3)*x0 + (1/3)*x3 + (1/3)*x6
    c[1] = (1/3)*x1 + (1/3)*x4 + (1/3)*x7
    c[2] = (1/3)*x2 + (1/3)*x5 + (1/3)*x8
    c[3] = t21*v0
    c[4] = t21*v1
    c[5] = t21*v2
    dc[0, 0] = 1/3
    dc[0, 3] = 1/3
    dc[0, 6] = 1/3
    dc[1, 1] = 1/3
    dc[1, 4] = 1/3
    dc[1, 7] = 1/3
    dc[2, 2] = 1/3
    dc[2, 5] = 1/3
    dc[2, 8] = 1/3
    dc[3, 0] = -dv1_0*t24 - dv2_0*t25
    dc[3, 1] = dv0_1*t27 - dv2_1*t25
    dc[3, 2] = dv0_2*t27 - dv1_2*t24
    dc[3, 3] = -dv1_3*t24 - dv2_3*t25
    dc[3, 4] = dv0_4*t27 - dv2_4*t25
    dc[3, 5] = dv0_5*t27 - dv1_5*t24
    dc[3, 6] = -dv1_6*t24 - dv2_6*t25
    dc[3, 7] = dv0_7*t27 - dv2_7*t25
    dc[3, 8] = dv0_8*t27 - dv1_8*t24
    dc[4, 0] = dv1_0*t30 - dv2_0*t28
    dc[4, 1] = -dv0_1*t24 - dv2_1*t28
    dc[4, 2] = -dv0_2*t24 + dv1_2*t21*t29
    dc[4, 3] = dv1_3*t30 - dv2_3*t28
    dc[4, 4] = -dv0_4*t24 - dv2_4*t28
    dc[4, 5] = -dv0_5*t24 + dv1_5*t21*t29
    dc[4, 6] = dv1_6*t30 - dv2_6*t28
    dc[4, 7] = -dv0_7*t24 - dv2_7*t28
    dc[4, 8] = -dv0_8*t24 + dv1_8*t21*t29
    dc[5, 0] = -dv1_0*t28 + dv2_0*t21*t31
    dc[5, 1] = -dv0_1*t25 + dv2_1*t21*t31
    dc[5, 2] = -dv0_2*t25 - dv1_2*t28
    dc[5, 3] = -dv1_3*t28 + dv2_3*t21*t31
    dc[5, 4] = -dv0_4*t25 + dv2_4*t21*t31
    dc[5, 5] = -dv0_5*t25 - dv1_5*t28
    dc[5, 6] = -dv1_6*t28 + dv2_6*t21*t31
    dc[5, 7] = -dv0_7*t25 + dv2_7*t21*t31
    dc[5, 8] = -dv0_8*t25 - dv1_8*t28


@numba.njit(cache=True)
def plane_quad4(x, c, dc):
    """Auxiliary plane of a quad4 slave facet: c = (x0, n0), centre and unit normal, and dc/d(facet coordinates)."""
    x0 = x[0]
    x1 = x[1]
    x2 = x[2]
    x3 = x[3]
    x4 = x[4]
    x5 = x[5]
    x6 = x[6]
    x7 = x[7]
    x8 = x[8]
    x9 = x[9]
    x10 = x[10]
    x11 = x[11]
    t0 = x1 - x7
    t1 = -t0
    t2 = x11 - x5
    t3 = x10 - x4
    t4 = x2 - x8
    t5 = -t4
    t6 = x0 - x6
    t7 = -t6
    t8 = x3 - x9
    t9 = -t8
    t10 = -t2
    t11 = -t3
    v0 = t1*t2 - t3*t5
    t12 = v0**2
    v1 = -t2*t7 + t5*t9
    t13 = v1**2
    v2 = -t1*t9 + t3*t7
    t14 = v2**2
    dv0_1 = t10
    dv0_2 = t3
    dv0_4 = t5
    dv0_5 = t0
    dv0_7 = t2
    dv0_8 = t11
    dv0_10 = t4
    dv0_11 = t1
    dv1_0 = t2
    dv1_2 = t8
    dv1_3 = t4
    dv1_5 = t7
    dv1_6 = t10
    dv1_8 = t9
    dv1_9 = t5
    dv1_11 = t6
    dv2_0 = t11
    dv2_1 = t9
    dv2_3 = t1
    dv2_4 = t6
    dv2_6 = t3
    dv2_7 = t8
    dv2_9 = t0
    dv2_10 = t7
    nv = math.sqrt(t12 + t13 + t14)
    t15 = 1/nv
    t16 = nv**(-3)
    t17 = t16*v0
    t18 = t17*v1
    t19 = t17*v2
    t20 = nv**(-2)
    t21 = t15*(-t12*t20 + 1)
    t22 = t16*v1*v2
    t23 = -t13*t20 + 1
    t24 = t15*t23
    t25 = -t14*t20 + 1
    dc[0, 1] = 0.0
    dc[0, 2] = 0.0
    dc[0, 4] = 0.0
    dc[0, 5] = 0.0
    dc[0, 7] = 0.0
    dc[0, 8] = 0.0
    dc[0, 10] = 0.0
    dc[0, 11] = 0.0
    dc[1, 0] = 0.0
    dc[1, 2] = 0.0
    dc[1, 3] = 0.0
    dc[1, 5] = 0.0
    dc[1, 6] = 0.0
    dc[1, 8] = 0.0
    dc[1, 9] = 0.0
    dc[1, 11] = 0.0
    dc[2, 0] = 0.0
    dc[2, 1] = 0.0
    dc[2, 3] = 0.0
    dc[2, 4] = 0.0
    dc[2, 6] = 0.0
    dc[2, 7] = 0.0
    dc[2, 9] = 0.0
    dc[2, 10] = 0.0
    c[0] = (1/4)*x0 + (1/4)*x3 + (1/4)*x6 + (1/4)*x9
    c[1] = (1/4)*x1 + (1/4)*x10 + (1/4)*x4 + (1/4)*x7
    c[2] = (1/4)*x11 + (1/4)*x2 + (1/4)*x5 + (1/4)*x8
    c[3] = t15*v0
    c[4] = t15*v1
    c[5] = t15*v2
    dc[0, 0] = 1/4
    dc[0, 3] = 1/4
    dc[0, 6] = 1/4
    dc[0, 9] = 1/4
    dc[1, 1] = 1/4
    dc[1, 4] = 1/4
    dc[1, 7] = 1/4
    dc[1, 10] = 1/4
    dc[2, 2] = 1/4
    dc[2, 5] = 1/4
    dc[2, 8] = 1/4
    dc[2, 11] = 1/4
    dc[3, 0] = -dv1_0*t18 - dv2_0*t19
    dc[3, 1] = dv0_1*t21 - dv2_1*t19
    dc[3, 2] = dv0_2*t21 - dv1_2*t18
    dc[3, 3] = -dv1_3*t18 - dv2_3*t19
    dc[3, 4] = dv0_4*t21 - dv2_4*t19
    dc[3, 5] = dv0_5*t21 - dv1_5*t18
    dc[3, 6] = -dv1_6*t18 - dv2_6*t19
    dc[3, 7] = dv0_7*t21 - dv2_7*t19
    dc[3, 8] = dv0_8*t21 - dv1_8*t18
    dc[3, 9] = -dv1_9*t18 - dv2_9*t19
    dc[3, 10] = dv0_10*t21 - dv2_10*t19
    dc[3, 11] = dv0_11*t21 - dv1_11*t18
    dc[4, 0] = dv1_0*t24 - dv2_0*t22
    dc[4, 1] = -dv0_1*t18 - dv2_1*t22
    dc[4, 2] = -dv0_2*t18 + dv1_2*t15*t23
    dc[4, 3] = dv1_3*t24 - dv2_3*t22
    dc[4, 4] = -dv0_4*t18 - dv2_4*t22
    dc[4, 5] = -dv0_5*t18 + dv1_5*t15*t23
    dc[4, 6] = dv1_6*t24 - dv2_6*t22
    dc[4, 7] = -dv0_7*t18 - dv2_7*t22
    dc[4, 8] = -dv0_8*t18 + dv1_8*t15*t23
    dc[4, 9] = dv1_9*t24 - dv2_9*t22
    dc[4, 10] = -dv0_10*t18 - dv2_10*t22
    dc[4, 11] = -dv0_11*t18 + dv1_11*t15*t23
    dc[5, 0] = -dv1_0*t22 + dv2_0*t15*t25
    dc[5, 1] = -dv0_1*t19 + dv2_1*t15*t25
    dc[5, 2] = -dv0_2*t19 - dv1_2*t22
    dc[5, 3] = -dv1_3*t22 + dv2_3*t15*t25
    dc[5, 4] = -dv0_4*t19 + dv2_4*t15*t25
    dc[5, 5] = -dv0_5*t19 - dv1_5*t22
    dc[5, 6] = -dv1_6*t22 + dv2_6*t15*t25
    dc[5, 7] = -dv0_7*t19 + dv2_7*t15*t25
    dc[5, 8] = -dv0_8*t19 - dv1_8*t22
    dc[5, 9] = -dv1_9*t22 + dv2_9*t15*t25
    dc[5, 10] = -dv0_10*t19 + dv2_10*t15*t25
    dc[5, 11] = -dv0_11*t19 - dv1_11*t22


@numba.njit(cache=True)
def project_on_plane(x, c, p, dp):
    """p = x - ((x - x0).n0) n0 and dp/d(x, x0, n0)."""
    x0 = x[0]
    x1 = x[1]
    x2 = x[2]
    c0 = c[0]
    c1 = c[1]
    c2 = c[2]
    c3 = c[3]
    c4 = c[4]
    c5 = c[5]
    t0 = -x0
    t1 = -c0 - t0
    t2 = c3*t1
    t3 = -x1
    t4 = -c1 - t3
    t5 = c4*t4
    t6 = -x2
    t7 = -c2 - t6
    t8 = c5*t7
    t9 = t5 + t8
    t10 = t2 + t9
    t11 = c3**2
    t12 = c3*c4
    t13 = -t12
    t14 = c3*c5
    t15 = -t14
    t16 = c4**2
    t17 = c4*c5
    t18 = -t17
    t19 = c5**2
    p[0] = -c3*t10 - t0
    p[1] = -c4*t10 - t3
    p[2] = -c5*t10 - t6
    dp[0, 0] = 1 - t11
    dp[0, 1] = t13
    dp[0, 2] = t15
    dp[0, 3] = t11
    dp[0, 4] = t12
    dp[0, 5] = t14
    dp[0, 6] = -2*t2 - t9
    dp[0, 7] = -c3*t4
    dp[0, 8] = -c3*t7
    dp[1, 0] = t13
    dp[1, 1] = 1 - t16
    dp[1, 2] = t18
    dp[1, 3] = t12
    dp[1, 4] = t16
    dp[1, 5] = t17
    dp[1, 6] = -c4*t1
    dp[1, 7] = -t2 - 2*t5 - t8
    dp[1, 8] = -c4*t7
    dp[2, 0] = t15
    dp[2, 1] = t18
    dp[2, 2] = 1 - t19
    dp[2, 3] = t14
    dp[2, 4] = t17
    dp[2, 5] = t19
    dp[2, 6] = -c5*t1
    dp[2, 7] = -c5*t4
    dp[2, 8] = -t2 - t5 - 2*t8


@numba.njit(cache=True)
def edge_crossing(v, X, dX):
    """Crossing X = pa + t (pb - pa) of the lines (pa, pb) and (qc, qd) in the plane of normal n0, t = ((qc - pa) x (qd - qc)).n0 / ((pb - pa) x (qd - qc)).n0, and dX/d(pa, pb, qc, qd, n0)."""
    v0 = v[0]
    v1 = v[1]
    v2 = v[2]
    v3 = v[3]
    v4 = v[4]
    v5 = v[5]
    v6 = v[6]
    v7 = v[7]
    v8 = v[8]
    v9 = v[9]
    v10 = v[10]
    v11 = v[11]
    v12 = v[12]
    v13 = v[13]
    v14 = v[14]
    t0 = -v7
    t1 = t0 + v1
    t2 = -t1
    t3 = -v8
    t4 = t3 + v11
    t5 = t0 + v10
    t6 = t3 + v2
    t7 = -t6
    t8 = t2*t4 - t5*t7
    t9 = v0 - v6
    t10 = -t9
    t11 = -v9
    t12 = t11 + v6
    t13 = -t12
    t14 = -t10*t4 + t13*t7
    t15 = t10*t5 - t13*t2
    t16 = v1 - v4
    t17 = -t16
    t18 = v2 - v5
    t19 = -t18
    t20 = t17*t4 - t19*t5
    t21 = v0 - v3
    t22 = -t21
    t23 = t13*t19 - t22*t4
    t24 = -t13*t17 + t22*t5
    t25 = -t5
    t26 = t25*v14 + t4*v13
    t27 = -t4
    t28 = t13*v14 + t27*v12
    t29 = t12*v13 + t5*v12
    t30 = v11 - v2
    t31 = v1 - v10
    t32 = t11 + v0
    num = t14*v13 + t15*v14 + t8*v12
    den = t20*v12 + t23*v13 + t24*v14
    t33 = 1/den
    t34 = num*t33
    t35 = num/den**2
    t37 = 1 - t34
    dnum_0 = t26
    dden_0 = t26
    t36 = -dden_0*t35 + dnum_0*t33
    dnum_1 = t28
    dden_1 = t28
    t38 = -dden_1*t35 + dnum_1*t33
    dnum_2 = t29
    dden_2 = t29
    t39 = -dden_2*t35 + dnum_2*t33
    dnum_3 = 0
    dden_3 = t27*v13 + t5*v14
    t40 = -dden_3*t35 + dnum_3*t33
    dnum_4 = 0
    dden_4 = t12*v14 + t4*v12
    t41 = -dden_4*t35 + dnum_4*t33
    dnum_5 = 0
    dden_5 = t13*v13 + t25*v12
    t42 = -dden_5*t35 + dnum_5*t33
    dnum_6 = -t30*v13 - t31*v14
    dden_6 = t17*v14 + t18*v13
    t43 = -dden_6*t35 + dnum_6*t33
    dnum_7 = t30*v12 + t32*v14
    dden_7 = t19*v12 + t21*v14
    t44 = -dden_7*t35 + dnum_7*t33
    dnum_8 = t31*v12 - t32*v13
    dden_8 = t16*v12 + t22*v13
    t45 = -dden_8*t35 + dnum_8*t33
    dnum_9 = t1*v14 + t7*v13
    dden_9 = t16*v14 + t19*v13
    t46 = -dden_9*t35 + dnum_9*t33
    dnum_10 = t10*v14 + t6*v12
    dden_10 = t18*v12 + t22*v14
    t47 = -dden_10*t35 + dnum_10*t33
    dnum_11 = t2*v12 + t9*v13
    dden_11 = t17*v12 + t21*v13
    t48 = -dden_11*t35 + dnum_11*t33
    dnum_12 = t8
    dden_12 = t20
    t49 = -dden_12*t35 + dnum_12*t33
    dnum_13 = t14
    dden_13 = t23
    t50 = -dden_13*t35 + dnum_13*t33
    dnum_14 = t15
    dden_14 = t24
    t51 = -dden_14*t35 + dnum_14*t33
    X[0] = t22*t34 + v0
    X[1] = t17*t34 + v1
    X[2] = t19*t34 + v2
    dX[0, 0] = t22*t36 + t37
    dX[0, 1] = t22*t38
    dX[0, 2] = t22*t39
    dX[0, 3] = t22*t40 + t34
    dX[0, 4] = t22*t41
    dX[0, 5] = t22*t42
    dX[0, 6] = t22*t43
    dX[0, 7] = t22*t44
    dX[0, 8] = t22*t45
    dX[0, 9] = t22*t46
    dX[0, 10] = t22*t47
    dX[0, 11] = t22*t48
    dX[0, 12] = t22*t49
    dX[0, 13] = t22*t50
    dX[0, 14] = t22*t51
    dX[1, 0] = t17*t36
    dX[1, 1] = t17*t38 + t37
    dX[1, 2] = t17*t39
    dX[1, 3] = t17*t40
    dX[1, 4] = t17*t41 + t34
    dX[1, 5] = t17*t42
    dX[1, 6] = t17*t43
    dX[1, 7] = t17*t44
    dX[1, 8] = t17*t45
    dX[1, 9] = t17*t46
    dX[1, 10] = t17*t47
    dX[1, 11] = t17*t48
    dX[1, 12] = t17*t49
    dX[1, 13] = t17*t50
    dX[1, 14] = t17*t51
    dX[2, 0] = t19*t36
    dX[2, 1] = t19*t38
    dX[2, 2] = t19*t39 + t37
    dX[2, 3] = t19*t40
    dX[2, 4] = t19*t41
    dX[2, 5] = t19*t42 + t34
    dX[2, 6] = t19*t43
    dX[2, 7] = t19*t44
    dX[2, 8] = t19*t45
    dX[2, 9] = t19*t46
    dX[2, 10] = t19*t47
    dX[2, 11] = t19*t48
    dX[2, 12] = t19*t49
    dX[2, 13] = t19*t50
    dX[2, 14] = t19*t51


@numba.njit(cache=True)
def cell_jacobian(v, J, dJ):
    """J = n0 . ((v2 - v1) x (v3 - v1)), twice the signed cell area on the auxiliary plane of unit normal n0, and dJ/d(v1, v2, v3). The vertices lie in the plane, so (v2 - v1) x (v3 - v1) is parallel to n0 and J does not vary with n0 to first order (n0 . dn0 = 0)."""
    v0 = v[0]
    v1 = v[1]
    v2 = v[2]
    v3 = v[3]
    v4 = v[4]
    v5 = v[5]
    v6 = v[6]
    v7 = v[7]
    v8 = v[8]
    v9 = v[9]
    v10 = v[10]
    v11 = v[11]
    t0 = v1 - v4
    t1 = -t0
    t2 = -v8
    t3 = t2 + v2
    t4 = -t3
    t5 = -v7
    t6 = t5 + v1
    t7 = -t6
    t8 = v2 - v5
    t9 = -t8
    t10 = v0 - v3
    t11 = -t10
    t12 = -v6
    t13 = t12 + v0
    t14 = -t13
    t15 = t2 + v5
    t16 = t5 + v4
    t17 = t12 + v3
    w0 = t1*t4 - t7*t9
    w1 = -t11*t4 + t14*t9
    w2 = -t1*t14 + t11*t7
    jc = v10*w1 + v11*w2 + v9*w0
    J[0] = jc
    dJ[0, 0] = -t15*v10 + t16*v11
    dJ[0, 1] = t15*v9 - t17*v11
    dJ[0, 2] = -t16*v9 + t17*v10
    dJ[0, 3] = t3*v10 + t7*v11
    dJ[0, 4] = t13*v11 + t4*v9
    dJ[0, 5] = t14*v10 + t6*v9
    dJ[0, 6] = t0*v11 + t9*v10
    dJ[0, 7] = t11*v11 + t8*v9
    dJ[0, 8] = t1*v9 + t10*v10


@numba.njit(cache=True)
def point_moments_tri3_tri3(q, val, dval):
    """Increments of Me (ks x ks, row-major), De (ks), Q (ks x km) at one point of a tri3 slave / tri3 master pair, w N_i N_k, w N_i, w N_i Nm_l, and their derivatives w.r.t. (xi_s, eta_s, xi_m, eta_m, w)."""
    xi = q[0]
    eta = q[1]
    mxi = q[2]
    meta = q[3]
    w = q[4]
    t0 = -eta - xi + 1
    t1 = t0**2
    t2 = t0*w
    t3 = t2*xi
    t4 = eta*t2
    t5 = xi**2
    t6 = w*xi
    t7 = eta*t6
    t8 = eta**2
    t9 = eta*w
    t10 = -meta - mxi + 1
    t11 = w*(2*eta + 2*xi - 2)
    t12 = -t2
    t13 = -t12 - t6
    t14 = -t6
    t15 = t0*xi
    t16 = -t9
    t17 = -t12 - t9
    t18 = eta*t0
    t19 = eta*xi
    t20 = -w
    t21 = t10*w
    t22 = -t21
    t23 = mxi*w
    t24 = -t23
    t25 = meta*w
    t26 = -t25
    dval[0, 2] = 0.0
    dval[0, 3] = 0.0
    dval[1, 2] = 0.0
    dval[1, 3] = 0.0
    dval[2, 2] = 0.0
    dval[2, 3] = 0.0
    dval[3, 2] = 0.0
    dval[3, 3] = 0.0
    dval[4, 1] = 0.0
    dval[4, 2] = 0.0
    dval[4, 3] = 0.0
    dval[5, 2] = 0.0
    dval[5, 3] = 0.0
    dval[6, 2] = 0.0
    dval[6, 3] = 0.0
    dval[7, 2] = 0.0
    dval[7, 3] = 0.0
    dval[8, 0] = 0.0
    dval[8, 2] = 0.0
    dval[8, 3] = 0.0
    dval[9, 2] = 0.0
    dval[9, 3] = 0.0
    dval[10, 1] = 0.0
    dval[10, 2] = 0.0
    dval[10, 3] = 0.0
    dval[11, 0] = 0.0
    dval[11, 2] = 0.0
    dval[11, 3] = 0.0
    dval[13, 3] = 0.0
    dval[14, 2] = 0.0
    dval[15, 1] = 0.0
    dval[16, 1] = 0.0
    dval[16, 3] = 0.0
    dval[17, 1] = 0.0
    dval[17, 2] = 0.0
    dval[18, 0] = 0.0
    dval[19, 0] = 0.0
    dval[19, 3] = 0.0
    dval[20, 0] = 0.0
    dval[20, 2] = 0.0
    val[0] = t1*w
    val[1] = t3
    val[2] = t4
    val[3] = t3
    val[4] = t5*w
    val[5] = t7
    val[6] = t4
    val[7] = t7
    val[8] = t8*w
    val[9] = t2
    val[10] = t6
    val[11] = t9
    val[12] = t10*t2
    val[13] = mxi*t2
    val[14] = meta*t2
    val[15] = t10*t6
    val[16] = mxi*t6
    val[17] = meta*t6
    val[18] = t10*t9
    val[19] = mxi*t9
    val[20] = meta*t9
    dval[0, 0] = t11
    dval[0, 1] = t11
    dval[0, 4] = t1
    dval[1, 0] = t13
    dval[1, 1] = t14
    dval[1, 4] = t15
    dval[2, 0] = t16
    dval[2, 1] = t17
    dval[2, 4] = t18
    dval[3, 0] = t13
    dval[3, 1] = t14
    dval[3, 4] = t15
    dval[4, 0] = 2*t6
    dval[4, 4] = t5
    dval[5, 0] = t9
    dval[5, 1] = t6
    dval[5, 4] = t19
    dval[6, 0] = t16
    dval[6, 1] = t17
    dval[6, 4] = t18
    dval[7, 0] = t9
    dval[7, 1] = t6
    dval[7, 4] = t19
    dval[8, 1] = 2*t9
    dval[8, 4] = t8
    dval[9, 0] = t20
    dval[9, 1] = t20
    dval[9, 4] = t0
    dval[10, 0] = w
    dval[10, 4] = xi
    dval[11, 1] = w
    dval[11, 4] = eta
    dval[12, 0] = t22
    dval[12, 1] = t22
    dval[12, 2] = t12
    dval[12, 3] = t12
    dval[12, 4] = t0*t10
    dval[13, 0] = t24
    dval[13, 1] = t24
    dval[13, 2] = t2
    dval[13, 4] = mxi*t0
    dval[14, 0] = t26
    dval[14, 1] = t26
    dval[14, 3] = t2
    dval[14, 4] = meta*t0
    dval[15, 0] = t21
    dval[15, 2] = t14
    dval[15, 3] = t14
    dval[15, 4] = t10*xi
    dval[16, 0] = t23
    dval[16, 2] = t6
    dval[16, 4] = mxi*xi
    dval[17, 0] = t25
    dval[17, 3] = t6
    dval[17, 4] = meta*xi
    dval[18, 1] = t21
    dval[18, 2] = t16
    dval[18, 3] = t16
    dval[18, 4] = eta*t10
    dval[19, 1] = t23
    dval[19, 2] = t9
    dval[19, 4] = eta*mxi
    dval[20, 1] = t25
    dval[20, 3] = t9
    dval[20, 4] = eta*meta


@numba.njit(cache=True)
def point_moments_tri3_quad4(q, val, dval):
    """Increments of Me (ks x ks, row-major), De (ks), Q (ks x km) at one point of a tri3 slave / quad4 master pair, w N_i N_k, w N_i, w N_i Nm_l, and their derivatives w.r.t. (xi_s, eta_s, xi_m, eta_m, w)."""
    xi = q[0]
    eta = q[1]
    mxi = q[2]
    meta = q[3]
    w = q[4]
    t0 = -eta - xi + 1
    t1 = t0**2
    t2 = t0*w
    t3 = t2*xi
    t4 = eta*t2
    t5 = xi**2
    t6 = w*xi
    t7 = eta*t6
    t8 = eta**2
    t9 = eta*w
    t10 = 1 - mxi
    t11 = 1/4 - 1/4*meta
    t12 = t10*t11
    t13 = mxi + 1
    t14 = t11*t2
    t15 = meta + 1
    t16 = (1/4)*t2
    t17 = t13*t16
    t18 = t10*t16
    t19 = t11*t13
    t20 = (1/4)*t15
    t21 = t13*t20
    t22 = t10*t20
    t23 = w*(2*eta + 2*xi - 2)
    t24 = -t0*w
    t25 = -t24 - t6
    t26 = -t6
    t27 = t0*xi
    t28 = -t9
    t29 = -t24 - t9
    t30 = eta*t0
    t31 = eta*xi
    t32 = -w
    t33 = t12*w
    t34 = -t33
    t35 = t19*w
    t36 = -t35
    t37 = t21*w
    t38 = -t37
    t39 = t15*t16
    t40 = t22*w
    t41 = -t40
    t42 = t11*t6
    t43 = (1/4)*t6
    t44 = t10*t43
    t45 = t13*t43
    t46 = t20*t6
    t47 = t11*t9
    t48 = (1/4)*t9
    t49 = t10*t48
    t50 = t13*t48
    t51 = t20*t9
    dval[0, 2] = 0.0
    dval[0, 3] = 0.0
    dval[1, 2] = 0.0
    dval[1, 3] = 0.0
    dval[2, 2] = 0.0
    dval[2, 3] = 0.0
    dval[3, 2] = 0.0
    dval[3, 3] = 0.0
    dval[4, 1] = 0.0
    dval[4, 2] = 0.0
    dval[4, 3] = 0.0
    dval[5, 2] = 0.0
    dval[5, 3] = 0.0
    dval[6, 2] = 0.0
    dval[6, 3] = 0.0
    dval[7, 2] = 0.0
    dval[7, 3] = 0.0
    dval[8, 0] = 0.0
    dval[8, 2] = 0.0
    dval[8, 3] = 0.0
    dval[9, 2] = 0.0
    dval[9, 3] = 0.0
    dval[10, 1] = 0.0
    dval[10, 2] = 0.0
    dval[10, 3] = 0.0
    dval[11, 0] = 0.0
    dval[11, 2] = 0.0
    dval[11, 3] = 0.0
    dval[16, 1] = 0.0
    dval[17, 1] = 0.0
    dval[18, 1] = 0.0
    dval[19, 1] = 0.0
    dval[20, 0] = 0.0
    dval[21, 0] = 0.0
    dval[22, 0] = 0.0
    dval[23, 0] = 0.0
    val[0] = t1*w
    val[1] = t3
    val[2] = t4
    val[3] = t3
    val[4] = t5*w
    val[5] = t7
    val[6] = t4
    val[7] = t7
    val[8] = t8*w
    val[9] = t2
    val[10] = t6
    val[11] = t9
    val[12] = t12*t2
    val[13] = t13*t14
    val[14] = t15*t17
    val[15] = t15*t18
    val[16] = t12*t6
    val[17] = t19*t6
    val[18] = t21*t6
    val[19] = t22*t6
    val[20] = t12*t9
    val[21] = t19*t9
    val[22] = t21*t9
    val[23] = t22*t9
    dval[0, 0] = t23
    dval[0, 1] = t23
    dval[0, 4] = t1
    dval[1, 0] = t25
    dval[1, 1] = t26
    dval[1, 4] = t27
    dval[2, 0] = t28
    dval[2, 1] = t29
    dval[2, 4] = t30
    dval[3, 0] = t25
    dval[3, 1] = t26
    dval[3, 4] = t27
    dval[4, 0] = 2*t6
    dval[4, 4] = t5
    dval[5, 0] = t9
    dval[5, 1] = t6
    dval[5, 4] = t31
    dval[6, 0] = t28
    dval[6, 1] = t29
    dval[6, 4] = t30
    dval[7, 0] = t9
    dval[7, 1] = t6
    dval[7, 4] = t31
    dval[8, 1] = 2*t9
    dval[8, 4] = t8
    dval[9, 0] = t32
    dval[9, 1] = t32
    dval[9, 4] = t0
    dval[10, 0] = w
    dval[10, 4] = xi
    dval[11, 1] = w
    dval[11, 4] = eta
    dval[12, 0] = t34
    dval[12, 1] = t34
    dval[12, 2] = -t14
    dval[12, 3] = -t18
    dval[12, 4] = t0*t12
    dval[13, 0] = t36
    dval[13, 1] = t36
    dval[13, 2] = t14
    dval[13, 3] = -t17
    dval[13, 4] = t0*t19
    dval[14, 0] = t38
    dval[14, 1] = t38
    dval[14, 2] = t39
    dval[14, 3] = t17
    dval[14, 4] = t0*t21
    dval[15, 0] = t41
    dval[15, 1] = t41
    dval[15, 2] = -t39
    dval[15, 3] = t18
    dval[15, 4] = t0*t22
    dval[16, 0] = t33
    dval[16, 2] = -t42
    dval[16, 3] = -t44
    dval[16, 4] = t12*xi
    dval[17, 0] = t35
    dval[17, 2] = t42
    dval[17, 3] = -t45
    dval[17, 4] = t19*xi
    dval[18, 0] = t37
    dval[18, 2] = t46
    dval[18, 3] = t45
    dval[18, 4] = t21*xi
    dval[19, 0] = t40
    dval[19, 2] = -t46
    dval[19, 3] = t44
    dval[19, 4] = t22*xi
    dval[20, 1] = t33
    dval[20, 2] = -t47
    dval[20, 3] = -t49
    dval[20, 4] = eta*t12
    dval[21, 1] = t35
    dval[21, 2] = t47
    dval[21, 3] = -t50
    dval[21, 4] = eta*t19
    dval[22, 1] = t37
    dval[22, 2] = t51
    dval[22, 3] = t50
    dval[22, 4] = eta*t21
    dval[23, 1] = t40
    dval[23, 2] = -t51
    dval[23, 3] = t49
    dval[23, 4] = eta*t22


@numba.njit(cache=True)
def point_moments_quad4_tri3(q, val, dval):
    """Increments of Me (ks x ks, row-major), De (ks), Q (ks x km) at one point of a quad4 slave / tri3 master pair, w N_i N_k, w N_i, w N_i Nm_l, and their derivatives w.r.t. (xi_s, eta_s, xi_m, eta_m, w)."""
    xi = q[0]
    eta = q[1]
    mxi = q[2]
    meta = q[3]
    w = q[4]
    t0 = 1 - xi
    t1 = t0**2
    t2 = 1 - eta
    t3 = (1/16)*t2**2
    t4 = t1*t3
    t5 = xi + 1
    t6 = t3*w
    t7 = t5*t6
    t8 = t0*t7
    t9 = eta + 1
    t10 = t2*t9
    t11 = t0*t5
    t12 = (1/16)*w
    t13 = t11*t12
    t14 = t10*t13
    t15 = (1/16)*t1
    t16 = t15*w
    t17 = t16*t9
    t18 = t17*t2
    t19 = t5**2
    t20 = t19*t3
    t21 = (1/16)*t19
    t22 = t21*w
    t23 = t10*t22
    t24 = (1/16)*t9**2
    t25 = t19*t24
    t26 = t24*w
    t27 = t11*t26
    t28 = t1*t24
    t29 = (1/4)*w
    t30 = t2*t29
    t31 = t0*t30
    t32 = t30*t5
    t33 = t29*t5
    t34 = t33*t9
    t35 = t0*t29
    t36 = t35*t9
    t37 = -meta - mxi + 1
    t38 = 2*xi
    t39 = t38 - 2
    t40 = 2*eta
    t41 = t40 - 2
    t42 = t0*t6 - t7
    t43 = t13*t41
    t44 = t11*t3
    t45 = t10*t12
    t46 = t0*t45 - t45*t5
    t47 = t13*t2 - t13*t9
    t48 = (1/16)*t10*t11
    t49 = t39*t45
    t50 = t16*t2 - t17
    t51 = t10*t15
    t52 = t38 + 2
    t53 = t45*t52
    t54 = t2*t22 - t22*t9
    t55 = t10*t21
    t56 = t40 + 2
    t57 = t0*t26 - t26*t5
    t58 = t13*t56
    t59 = t11*t24
    t60 = (1/4)*t2
    t61 = t0*t60
    t62 = t5*t60
    t63 = t29*t9
    t64 = (1/4)*t9
    t65 = t5*t64
    t66 = t0*t64
    t67 = t30*t37
    t68 = t35*t37
    t69 = -t31
    t70 = mxi*t30
    t71 = mxi*t35
    t72 = meta*t30
    t73 = meta*t35
    t74 = t33*t37
    t75 = -t32
    t76 = mxi*t33
    t77 = meta*t33
    t78 = t37*t63
    t79 = -t34
    t80 = mxi*t63
    t81 = meta*t63
    t82 = -t36
    dval[0, 2] = 0.0
    dval[0, 3] = 0.0
    dval[1, 2] = 0.0
    dval[1, 3] = 0.0
    dval[2, 2] = 0.0
    dval[2, 3] = 0.0
    dval[3, 2] = 0.0
    dval[3, 3] = 0.0
    dval[4, 2] = 0.0
    dval[4, 3] = 0.0
    dval[5, 2] = 0.0
    dval[5, 3] = 0.0
    dval[6, 2] = 0.0
    dval[6, 3] = 0.0
    dval[7, 2] = 0.0
    dval[7, 3] = 0.0
    dval[8, 2] = 0.0
    dval[8, 3] = 0.0
    dval[9, 2] = 0.0
    dval[9, 3] = 0.0
    dval[10, 2] = 0.0
    dval[10, 3] = 0.0
    dval[11, 2] = 0.0
    dval[11, 3] = 0.0
    dval[12, 2] = 0.0
    dval[12, 3] = 0.0
    dval[13, 2] = 0.0
    dval[13, 3] = 0.0
    dval[14, 2] = 0.0
    dval[14, 3] = 0.0
    dval[15, 2] = 0.0
    dval[15, 3] = 0.0
    dval[16, 2] = 0.0
    dval[16, 3] = 0.0
    dval[17, 2] = 0.0
    dval[17, 3] = 0.0
    dval[18, 2] = 0.0
    dval[18, 3] = 0.0
    dval[19, 2] = 0.0
    dval[19, 3] = 0.0
    dval[21, 3] = 0.0
    dval[22, 2] = 0.0
    dval[24, 3] = 0.0
    dval[25, 2] = 0.0
    dval[27, 3] = 0.0
    dval[28, 2] = 0.0
    dval[30, 3] = 0.0
    dval[31, 2] = 0.0
    val[0] = t4*w
    val[1] = t8
    val[2] = t14
    val[3] = t18
    val[4] = t8
    val[5] = t20*w
    val[6] = t23
    val[7] = t14
    val[8] = t14
    val[9] = t23
    val[10] = t25*w
    val[11] = t27
    val[12] = t18
    val[13] = t14
    val[14] = t27
    val[15] = t28*w
    val[16] = t31
    val[17] = t32
    val[18] = t34
    val[19] = t36
    val[20] = t31*t37
    val[21] = mxi*t31
    val[22] = meta*t31
    val[23] = t32*t37
    val[24] = mxi*t32
    val[25] = meta*t32
    val[26] = t34*t37
    val[27] = mxi*t34
    val[28] = meta*t34
    val[29] = t36*t37
    val[30] = mxi*t36
    val[31] = meta*t36
    dval[0, 0] = t39*t6
    dval[0, 1] = t16*t41
    dval[0, 4] = t4
    dval[1, 0] = t42
    dval[1, 1] = t43
    dval[1, 4] = t44
    dval[2, 0] = t46
    dval[2, 1] = t47
    dval[2, 4] = t48
    dval[3, 0] = t49
    dval[3, 1] = t50
    dval[3, 4] = t51
    dval[4, 0] = t42
    dval[4, 1] = t43
    dval[4, 4] = t44
    dval[5, 0] = t52*t6
    dval[5, 1] = t22*t41
    dval[5, 4] = t20
    dval[6, 0] = t53
    dval[6, 1] = t54
    dval[6, 4] = t55
    dval[7, 0] = t46
    dval[7, 1] = t47
    dval[7, 4] = t48
    dval[8, 0] = t46
    dval[8, 1] = t47
    dval[8, 4] = t48
    dval[9, 0] = t53
    dval[9, 1] = t54
    dval[9, 4] = t55
    dval[10, 0] = t26*t52
    dval[10, 1] = t22*t56
    dval[10, 4] = t25
    dval[11, 0] = t57
    dval[11, 1] = t58
    dval[11, 4] = t59
    dval[12, 0] = t49
    dval[12, 1] = t50
    dval[12, 4] = t51
    dval[13, 0] = t46
    dval[13, 1] = t47
    dval[13, 4] = t48
    dval[14, 0] = t57
    dval[14, 1] = t58
    dval[14, 4] = t59
    dval[15, 0] = t26*t39
    dval[15, 1] = t16*t56
    dval[15, 4] = t28
    dval[16, 0] = -t30
    dval[16, 1] = -t35
    dval[16, 4] = t61
    dval[17, 0] = t30
    dval[17, 1] = -t33
    dval[17, 4] = t62
    dval[18, 0] = t63
    dval[18, 1] = t33
    dval[18, 4] = t65
    dval[19, 0] = -t63
    dval[19, 1] = t35
    dval[19, 4] = t66
    dval[20, 0] = -t67
    dval[20, 1] = -t68
    dval[20, 2] = t69
    dval[20, 3] = t69
    dval[20, 4] = t37*t61
    dval[21, 0] = -t70
    dval[21, 1] = -t71
    dval[21, 2] = t31
    dval[21, 4] = mxi*t61
    dval[22, 0] = -t72
    dval[22, 1] = -t73
    dval[22, 3] = t31
    dval[22, 4] = meta*t61
    dval[23, 0] = t67
    dval[23, 1] = -t74
    dval[23, 2] = t75
    dval[23, 3] = t75
    dval[23, 4] = t37*t62
    dval[24, 0] = t70
    dval[24, 1] = -t76
    dval[24, 2] = t32
    dval[24, 4] = mxi*t62
    dval[25, 0] = t72
    dval[25, 1] = -t77
    dval[25, 3] = t32
    dval[25, 4] = meta*t62
    dval[26, 0] = t78
    dval[26, 1] = t74
    dval[26, 2] = t79
    dval[26, 3] = t79
    dval[26, 4] = t37*t65
    dval[27, 0] = t80
    dval[27, 1] = t76
    dval[27, 2] = t34
    dval[27, 4] = mxi*t65
    dval[28, 0] = t81
    dval[28, 1] = t77
    dval[28, 3] = t34
    dval[28, 4] = meta*t65
    dval[29, 0] = -t78
    dval[29, 1] = t68
    dval[29, 2] = t82
    dval[29, 3] = t82
    dval[29, 4] = t37*t66
    dval[30, 0] = -t80
    dval[30, 1] = t71
    dval[30, 2] = t36
    dval[30, 4] = mxi*t66
    dval[31, 0] = -t81
    dval[31, 1] = t73
    dval[31, 3] = t36
    dval[31, 4] = meta*t66


@numba.njit(cache=True)
def point_moments_quad4_quad4(q, val, dval):
    """Increments of Me (ks x ks, row-major), De (ks), Q (ks x km) at one point of a quad4 slave / quad4 master pair, w N_i N_k, w N_i, w N_i Nm_l, and their derivatives w.r.t. (xi_s, eta_s, xi_m, eta_m, w)."""
    xi = q[0]
    eta = q[1]
    mxi = q[2]
    meta = q[3]
    w = q[4]
    t0 = 1 - xi
    t1 = t0**2
    t2 = 1 - eta
    t3 = (1/16)*t2**2
    t4 = t1*t3
    t5 = xi + 1
    t6 = t3*w
    t7 = t5*t6
    t8 = t0*t7
    t9 = eta + 1
    t10 = t2*t9
    t11 = t0*t5
    t12 = (1/16)*w
    t13 = t11*t12
    t14 = t10*t13
    t15 = (1/16)*t1
    t16 = t15*w
    t17 = t16*t9
    t18 = t17*t2
    t19 = t5**2
    t20 = t19*t3
    t21 = (1/16)*t19
    t22 = t21*w
    t23 = t10*t22
    t24 = (1/16)*t9**2
    t25 = t19*t24
    t26 = t24*w
    t27 = t11*t26
    t28 = t1*t24
    t29 = (1/4)*w
    t30 = t2*t29
    t31 = t29*t5
    t32 = t0*t29
    t33 = 1 - meta
    t34 = t12*t33
    t35 = 1 - mxi
    t36 = t2*t35
    t37 = t34*t36
    t38 = mxi + 1
    t39 = t0*t34
    t40 = t2*t39
    t41 = meta + 1
    t42 = t2*t38
    t43 = t0*t42
    t44 = t12*t43
    t45 = t0*t36
    t46 = t12*t45
    t47 = t34*t42
    t48 = t12*t41
    t49 = t42*t48
    t50 = t36*t48
    t51 = t34*t5
    t52 = t35*t51
    t53 = t38*t51
    t54 = t48*t5
    t55 = t38*t54
    t56 = t35*t54
    t57 = t35*t39
    t58 = t38*t39
    t59 = t0*t48
    t60 = t38*t59
    t61 = t35*t59
    t62 = 2*xi
    t63 = t62 - 2
    t64 = 2*eta
    t65 = t64 - 2
    t66 = t0*t6 - t7
    t67 = t13*t65
    t68 = t11*t3
    t69 = t10*t12
    t70 = t0*t69 - t5*t69
    t71 = t13*t2 - t13*t9
    t72 = (1/16)*t10*t11
    t73 = t63*t69
    t74 = t16*t2 - t17
    t75 = t10*t15
    t76 = t62 + 2
    t77 = t69*t76
    t78 = t2*t22 - t22*t9
    t79 = t10*t21
    t80 = t64 + 2
    t81 = t0*t26 - t26*t5
    t82 = t13*t80
    t83 = t11*t24
    t84 = (1/4)*t2
    t85 = t29*t9
    t86 = (1/4)*t9
    t87 = (1/16)*t33
    t88 = t2*t59
    t89 = (1/16)*t41
    t90 = t2*t51
    t91 = t36*t5
    t92 = t12*t91
    t93 = t42*t5
    t94 = t12*t93
    t95 = t2*t54
    t96 = t35*t9
    t97 = t34*t96
    t98 = t51*t9
    t99 = t5*t96
    t100 = t12*t99
    t101 = t38*t9
    t102 = t101*t34
    t103 = t101*t5
    t104 = t103*t12
    t105 = t101*t48
    t106 = t54*t9
    t107 = t48*t96
    t108 = t39*t9
    t109 = t0*t96
    t110 = t109*t12
    t111 = t0*t101
    t112 = t111*t12
    t113 = t59*t9
    dval[0, 2] = 0.0
    dval[0, 3] = 0.0
    dval[1, 2] = 0.0
    dval[1, 3] = 0.0
    dval[2, 2] = 0.0
    dval[2, 3] = 0.0
    dval[3, 2] = 0.0
    dval[3, 3] = 0.0
    dval[4, 2] = 0.0
    dval[4, 3] = 0.0
    dval[5, 2] = 0.0
    dval[5, 3] = 0.0
    dval[6, 2] = 0.0
    dval[6, 3] = 0.0
    dval[7, 2] = 0.0
    dval[7, 3] = 0.0
    dval[8, 2] = 0.0
    dval[8, 3] = 0.0
    dval[9, 2] = 0.0
    dval[9, 3] = 0.0
    dval[10, 2] = 0.0
    dval[10, 3] = 0.0
    dval[11, 2] = 0.0
    dval[11, 3] = 0.0
    dval[12, 2] = 0.0
    dval[12, 3] = 0.0
    dval[13, 2] = 0.0
    dval[13, 3] = 0.0
    dval[14, 2] = 0.0
    dval[14, 3] = 0.0
    dval[15, 2] = 0.0
    dval[15, 3] = 0.0
    dval[16, 2] = 0.0
    dval[16, 3] = 0.0
    dval[17, 2] = 0.0
    dval[17, 3] = 0.0
    dval[18, 2] = 0.0
    dval[18, 3] = 0.0
    dval[19, 2] = 0.0
    dval[19, 3] = 0.0
    val[0] = t4*w
    val[1] = t8
    val[2] = t14
    val[3] = t18
    val[4] = t8
    val[5] = t20*w
    val[6] = t23
    val[7] = t14
    val[8] = t14
    val[9] = t23
    val[10] = t25*w
    val[11] = t27
    val[12] = t18
    val[13] = t14
    val[14] = t27
    val[15] = t28*w
    val[16] = t0*t30
    val[17] = t30*t5
    val[18] = t31*t9
    val[19] = t32*t9
    val[20] = t0*t37
    val[21] = t38*t40
    val[22] = t41*t44
    val[23] = t41*t46
    val[24] = t37*t5
    val[25] = t47*t5
    val[26] = t49*t5
    val[27] = t5*t50
    val[28] = t52*t9
    val[29] = t53*t9
    val[30] = t55*t9
    val[31] = t56*t9
    val[32] = t57*t9
    val[33] = t58*t9
    val[34] = t60*t9
    val[35] = t61*t9
    dval[0, 0] = t6*t63
    dval[0, 1] = t16*t65
    dval[0, 4] = t4
    dval[1, 0] = t66
    dval[1, 1] = t67
    dval[1, 4] = t68
    dval[2, 0] = t70
    dval[2, 1] = t71
    dval[2, 4] = t72
    dval[3, 0] = t73
    dval[3, 1] = t74
    dval[3, 4] = t75
    dval[4, 0] = t66
    dval[4, 1] = t67
    dval[4, 4] = t68
    dval[5, 0] = t6*t76
    dval[5, 1] = t22*t65
    dval[5, 4] = t20
    dval[6, 0] = t77
    dval[6, 1] = t78
    dval[6, 4] = t79
    dval[7, 0] = t70
    dval[7, 1] = t71
    dval[7, 4] = t72
    dval[8, 0] = t70
    dval[8, 1] = t71
    dval[8, 4] = t72
    dval[9, 0] = t77
    dval[9, 1] = t78
    dval[9, 4] = t79
    dval[10, 0] = t26*t76
    dval[10, 1] = t22*t80
    dval[10, 4] = t25
    dval[11, 0] = t81
    dval[11, 1] = t82
    dval[11, 4] = t83
    dval[12, 0] = t73
    dval[12, 1] = t74
    dval[12, 4] = t75
    dval[13, 0] = t70
    dval[13, 1] = t71
    dval[13, 4] = t72
    dval[14, 0] = t81
    dval[14, 1] = t82
    dval[14, 4] = t83
    dval[15, 0] = t26*t63
    dval[15, 1] = t16*t80
    dval[15, 4] = t28
    dval[16, 0] = -t30
    dval[16, 1] = -t32
    dval[16, 4] = t0*t84
    dval[17, 0] = t30
    dval[17, 1] = -t31
    dval[17, 4] = t5*t84
    dval[18, 0] = t85
    dval[18, 1] = t31
    dval[18, 4] = t5*t86
    dval[19, 0] = -t85
    dval[19, 1] = t32
    dval[19, 4] = t0*t86
    dval[20, 0] = -t37
    dval[20, 1] = -t57
    dval[20, 2] = -t40
    dval[20, 3] = -t46
    dval[20, 4] = t45*t87
    dval[21, 0] = -t47
    dval[21, 1] = -t58
    dval[21, 2] = t40
    dval[21, 3] = -t44
    dval[21, 4] = t43*t87
    dval[22, 0] = -t49
    dval[22, 1] = -t60
    dval[22, 2] = t88
    dval[22, 3] = t44
    dval[22, 4] = t43*t89
    dval[23, 0] = -t50
    dval[23, 1] = -t61
    dval[23, 2] = -t88
    dval[23, 3] = t46
    dval[23, 4] = t45*t89
    dval[24, 0] = t37
    dval[24, 1] = -t52
    dval[24, 2] = -t90
    dval[24, 3] = -t92
    dval[24, 4] = t87*t91
    dval[25, 0] = t47
    dval[25, 1] = -t53
    dval[25, 2] = t90
    dval[25, 3] = -t94
    dval[25, 4] = t87*t93
    dval[26, 0] = t49
    dval[26, 1] = -t55
    dval[26, 2] = t95
    dval[26, 3] = t94
    dval[26, 4] = t89*t93
    dval[27, 0] = t50
    dval[27, 1] = -t56
    dval[27, 2] = -t95
    dval[27, 3] = t92
    dval[27, 4] = t89*t91
    dval[28, 0] = t97
    dval[28, 1] = t52
    dval[28, 2] = -t98
    dval[28, 3] = -t100
    dval[28, 4] = t87*t99
    dval[29, 0] = t102
    dval[29, 1] = t53
    dval[29, 2] = t98
    dval[29, 3] = -t104
    dval[29, 4] = t103*t87
    dval[30, 0] = t105
    dval[30, 1] = t55
    dval[30, 2] = t106
    dval[30, 3] = t104
    dval[30, 4] = t103*t89
    dval[31, 0] = t107
    dval[31, 1] = t56
    dval[31, 2] = -t106
    dval[31, 3] = t100
    dval[31, 4] = t89*t99
    dval[32, 0] = -t97
    dval[32, 1] = t57
    dval[32, 2] = -t108
    dval[32, 3] = -t110
    dval[32, 4] = t109*t87
    dval[33, 0] = -t102
    dval[33, 1] = t58
    dval[33, 2] = t108
    dval[33, 3] = -t112
    dval[33, 4] = t111*t87
    dval[34, 0] = -t105
    dval[34, 1] = t60
    dval[34, 2] = t113
    dval[34, 3] = t112
    dval[34, 4] = t111*t89
    dval[35, 0] = -t107
    dval[35, 1] = t61
    dval[35, 2] = -t113
    dval[35, 3] = t110
    dval[35, 4] = t109*t89


@numba.njit(cache=True)
def plane_tri3_val(x, c):
    """Auxiliary plane of a tri3 slave facet: c = (x0, n0), centre and unit normal, and dc/d(facet coordinates). Values only: the derivative output is left out."""
    x0 = x[0]
    x1 = x[1]
    x2 = x[2]
    x3 = x[3]
    x4 = x[4]
    x5 = x[5]
    x6 = x[6]
    x7 = x[7]
    x8 = x[8]
    t0 = -x1 + x4
    t1 = -x2 + x8
    t2 = -x1 + x7
    t3 = -x2 + x5
    t4 = -x0 + x3
    t5 = -x0 + x6
    v0 = t0*t1 - t2*t3
    v1 = -t1*t4 + t3*t5
    v2 = -t0*t5 + t2*t4
    nv = math.sqrt(v0**2 + v1**2 + v2**2)
    t6 = 1/nv
    c[0] = (1/3)*x0 + (1/3)*x3 + (1/3)*x6
    c[1] = (1/3)*x1 + (1/3)*x4 + (1/3)*x7
    c[2] = (1/3)*x2 + (1/3)*x5 + (1/3)*x8
    c[3] = t6*v0
    c[4] = t6*v1
    c[5] = t6*v2


@numba.njit(cache=True)
def plane_quad4_val(x, c):
    """Auxiliary plane of a quad4 slave facet: c = (x0, n0), centre and unit normal, and dc/d(facet coordinates). Values only: the derivative output is left out."""
    x0 = x[0]
    x1 = x[1]
    x2 = x[2]
    x3 = x[3]
    x4 = x[4]
    x5 = x[5]
    x6 = x[6]
    x7 = x[7]
    x8 = x[8]
    x9 = x[9]
    x10 = x[10]
    x11 = x[11]
    t0 = -x1 + x7
    t1 = x11 - x5
    t2 = x10 - x4
    t3 = -x2 + x8
    t4 = -x0 + x6
    t5 = -x3 + x9
    v0 = t0*t1 - t2*t3
    v1 = -t1*t4 + t3*t5
    v2 = -t0*t5 + t2*t4
    nv = math.sqrt(v0**2 + v1**2 + v2**2)
    t6 = 1/nv
    c[0] = (1/4)*x0 + (1/4)*x3 + (1/4)*x6 + (1/4)*x9
    c[1] = (1/4)*x1 + (1/4)*x10 + (1/4)*x4 + (1/4)*x7
    c[2] = (1/4)*x11 + (1/4)*x2 + (1/4)*x5 + (1/4)*x8
    c[3] = t6*v0
    c[4] = t6*v1
    c[5] = t6*v2


@numba.njit(cache=True)
def project_on_plane_val(x, c, p):
    """p = x - ((x - x0).n0) n0 and dp/d(x, x0, n0). Values only: the derivative output is left out."""
    x0 = x[0]
    x1 = x[1]
    x2 = x[2]
    c0 = c[0]
    c1 = c[1]
    c2 = c[2]
    c3 = c[3]
    c4 = c[4]
    c5 = c[5]
    t0 = -x0
    t1 = -x1
    t2 = -x2
    t3 = c3*(-c0 - t0) + c4*(-c1 - t1) + c5*(-c2 - t2)
    p[0] = -c3*t3 - t0
    p[1] = -c4*t3 - t1
    p[2] = -c5*t3 - t2


@numba.njit(cache=True)
def edge_crossing_val(v, X):
    """Crossing X = pa + t (pb - pa) of the lines (pa, pb) and (qc, qd) in the plane of normal n0, t = ((qc - pa) x (qd - qc)).n0 / ((pb - pa) x (qd - qc)).n0, and dX/d(pa, pb, qc, qd, n0). Values only: the derivative output is left out."""
    v0 = v[0]
    v1 = v[1]
    v2 = v[2]
    v3 = v[3]
    v4 = v[4]
    v5 = v[5]
    v6 = v[6]
    v7 = v[7]
    v8 = v[8]
    v9 = v[9]
    v10 = v[10]
    v11 = v[11]
    v12 = v[12]
    v13 = v[13]
    v14 = v[14]
    t0 = -v7
    t1 = -t0 - v1
    t2 = -v8
    t3 = t2 + v11
    t4 = t0 + v10
    t5 = -t2 - v2
    t6 = -v0 + v6
    t7 = -v6 + v9
    t8 = -v1 + v4
    t9 = -v2 + v5
    t10 = -v0 + v3
    num = v12*(t1*t3 - t4*t5) + v13*(-t3*t6 + t5*t7) + v14*(-t1*t7 + t4*t6)
    den = v12*(t3*t8 - t4*t9) + v13*(-t10*t3 + t7*t9) + v14*(t10*t4 - t7*t8)
    t11 = num/den
    X[0] = t10*t11 + v0
    X[1] = t11*t8 + v1
    X[2] = t11*t9 + v2


@numba.njit(cache=True)
def cell_jacobian_val(v, J):
    """J = n0 . ((v2 - v1) x (v3 - v1)), twice the signed cell area on the auxiliary plane of unit normal n0, and dJ/d(v1, v2, v3). The vertices lie in the plane, so (v2 - v1) x (v3 - v1) is parallel to n0 and J does not vary with n0 to first order (n0 . dn0 = 0). Values only: the derivative output is left out."""
    v0 = v[0]
    v1 = v[1]
    v2 = v[2]
    v3 = v[3]
    v4 = v[4]
    v5 = v[5]
    v6 = v[6]
    v7 = v[7]
    v8 = v[8]
    v9 = v[9]
    v10 = v[10]
    v11 = v[11]
    t0 = -v1 + v4
    t1 = -v2 + v8
    t2 = -v1 + v7
    t3 = -v2 + v5
    t4 = -v0 + v3
    t5 = -v0 + v6
    w0 = t0*t1 - t2*t3
    w1 = -t1*t4 + t3*t5
    w2 = -t0*t5 + t2*t4
    jc = v10*w1 + v11*w2 + v9*w0
    J[0] = jc


@numba.njit(cache=True)
def point_moments_tri3_tri3_val(q, val):
    """Increments of Me (ks x ks, row-major), De (ks), Q (ks x km) at one point of a tri3 slave / tri3 master pair, w N_i N_k, w N_i, w N_i Nm_l, and their derivatives w.r.t. (xi_s, eta_s, xi_m, eta_m, w). Values only: the derivative output is left out."""
    xi = q[0]
    eta = q[1]
    mxi = q[2]
    meta = q[3]
    w = q[4]
    t0 = -eta - xi + 1
    t1 = t0*w
    t2 = t1*xi
    t3 = eta*t1
    t4 = w*xi
    t5 = eta*t4
    t6 = eta*w
    t7 = -meta - mxi + 1
    val[0] = t0**2*w
    val[1] = t2
    val[2] = t3
    val[3] = t2
    val[4] = w*xi**2
    val[5] = t5
    val[6] = t3
    val[7] = t5
    val[8] = eta**2*w
    val[9] = t1
    val[10] = t4
    val[11] = t6
    val[12] = t1*t7
    val[13] = mxi*t1
    val[14] = meta*t1
    val[15] = t4*t7
    val[16] = mxi*t4
    val[17] = meta*t4
    val[18] = t6*t7
    val[19] = mxi*t6
    val[20] = meta*t6


@numba.njit(cache=True)
def point_moments_tri3_quad4_val(q, val):
    """Increments of Me (ks x ks, row-major), De (ks), Q (ks x km) at one point of a tri3 slave / quad4 master pair, w N_i N_k, w N_i, w N_i Nm_l, and their derivatives w.r.t. (xi_s, eta_s, xi_m, eta_m, w). Values only: the derivative output is left out."""
    xi = q[0]
    eta = q[1]
    mxi = q[2]
    meta = q[3]
    w = q[4]
    t0 = -eta - xi + 1
    t1 = t0*w
    t2 = t1*xi
    t3 = eta*t1
    t4 = w*xi
    t5 = eta*t4
    t6 = eta*w
    t7 = 1 - mxi
    t8 = 1 - meta
    t9 = (1/4)*t1
    t10 = t8*t9
    t11 = mxi + 1
    t12 = meta + 1
    t13 = t12*t9
    t14 = (1/4)*t4
    t15 = t14*t8
    t16 = t12*t14
    t17 = (1/4)*t6
    t18 = t17*t8
    t19 = t12*t17
    val[0] = t0**2*w
    val[1] = t2
    val[2] = t3
    val[3] = t2
    val[4] = w*xi**2
    val[5] = t5
    val[6] = t3
    val[7] = t5
    val[8] = eta**2*w
    val[9] = t1
    val[10] = t4
    val[11] = t6
    val[12] = t10*t7
    val[13] = t10*t11
    val[14] = t11*t13
    val[15] = t13*t7
    val[16] = t15*t7
    val[17] = t11*t15
    val[18] = t11*t16
    val[19] = t16*t7
    val[20] = t18*t7
    val[21] = t11*t18
    val[22] = t11*t19
    val[23] = t19*t7


@numba.njit(cache=True)
def point_moments_quad4_tri3_val(q, val):
    """Increments of Me (ks x ks, row-major), De (ks), Q (ks x km) at one point of a quad4 slave / tri3 master pair, w N_i N_k, w N_i, w N_i Nm_l, and their derivatives w.r.t. (xi_s, eta_s, xi_m, eta_m, w). Values only: the derivative output is left out."""
    xi = q[0]
    eta = q[1]
    mxi = q[2]
    meta = q[3]
    w = q[4]
    t0 = 1 - xi
    t1 = t0**2
    t2 = 1 - eta
    t3 = (1/16)*w
    t4 = t2**2*t3
    t5 = xi + 1
    t6 = t0*t5
    t7 = t4*t6
    t8 = t0*t2
    t9 = eta + 1
    t10 = t3*t9
    t11 = t10*t5*t8
    t12 = t10*t2
    t13 = t1*t12
    t14 = t5**2
    t15 = t12*t14
    t16 = t3*t9**2
    t17 = t16*t6
    t18 = (1/4)*w
    t19 = t18*t8
    t20 = t18*t5
    t21 = t2*t20
    t22 = t20*t9
    t23 = t0*t18*t9
    t24 = -meta - mxi + 1
    val[0] = t1*t4
    val[1] = t7
    val[2] = t11
    val[3] = t13
    val[4] = t7
    val[5] = t14*t4
    val[6] = t15
    val[7] = t11
    val[8] = t11
    val[9] = t15
    val[10] = t14*t16
    val[11] = t17
    val[12] = t13
    val[13] = t11
    val[14] = t17
    val[15] = t1*t16
    val[16] = t19
    val[17] = t21
    val[18] = t22
    val[19] = t23
    val[20] = t19*t24
    val[21] = mxi*t19
    val[22] = meta*t19
    val[23] = t21*t24
    val[24] = mxi*t21
    val[25] = meta*t21
    val[26] = t22*t24
    val[27] = mxi*t22
    val[28] = meta*t22
    val[29] = t23*t24
    val[30] = mxi*t23
    val[31] = meta*t23


@numba.njit(cache=True)
def point_moments_quad4_quad4_val(q, val):
    """Increments of Me (ks x ks, row-major), De (ks), Q (ks x km) at one point of a quad4 slave / quad4 master pair, w N_i N_k, w N_i, w N_i Nm_l, and their derivatives w.r.t. (xi_s, eta_s, xi_m, eta_m, w). Values only: the derivative output is left out."""
    xi = q[0]
    eta = q[1]
    mxi = q[2]
    meta = q[3]
    w = q[4]
    t0 = 1 - xi
    t1 = t0**2
    t2 = 1 - eta
    t3 = (1/16)*w
    t4 = t2**2*t3
    t5 = xi + 1
    t6 = t0*t5
    t7 = t4*t6
    t8 = t0*t2
    t9 = eta + 1
    t10 = t3*t9
    t11 = t10*t5
    t12 = t11*t8
    t13 = t10*t2
    t14 = t1*t13
    t15 = t5**2
    t16 = t13*t15
    t17 = t3*t9**2
    t18 = t17*t6
    t19 = (1/4)*w
    t20 = t19*t5
    t21 = t0*t9
    t22 = t3*t8
    t23 = 1 - meta
    t24 = 1 - mxi
    t25 = t23*t24
    t26 = mxi + 1
    t27 = t22*t26
    t28 = meta + 1
    t29 = t24*t28
    t30 = t25*t3
    t31 = t2*t5
    t32 = t3*t31
    t33 = t23*t26
    t34 = t26*t28
    t35 = t21*t3
    val[0] = t1*t4
    val[1] = t7
    val[2] = t12
    val[3] = t14
    val[4] = t7
    val[5] = t15*t4
    val[6] = t16
    val[7] = t12
    val[8] = t12
    val[9] = t16
    val[10] = t15*t17
    val[11] = t18
    val[12] = t14
    val[13] = t12
    val[14] = t18
    val[15] = t1*t17
    val[16] = t19*t8
    val[17] = t2*t20
    val[18] = t20*t9
    val[19] = t19*t21
    val[20] = t22*t25
    val[21] = t23*t27
    val[22] = t27*t28
    val[23] = t22*t29
    val[24] = t30*t31
    val[25] = t32*t33
    val[26] = t32*t34
    val[27] = t29*t32
    val[28] = t11*t25
    val[29] = t11*t33
    val[30] = t11*t34
    val[31] = t11*t29
    val[32] = t21*t30
    val[33] = t33*t35
    val[34] = t34*t35
    val[35] = t29*t35


@numba.njit(cache=True)
def _inverse3(A):
    """In-place inverse of a 3 x 3 matrix."""
    c00 = A[1, 1] * A[2, 2] - A[1, 2] * A[2, 1]
    c01 = A[0, 2] * A[2, 1] - A[0, 1] * A[2, 2]
    c02 = A[0, 1] * A[1, 2] - A[0, 2] * A[1, 1]
    c10 = A[1, 2] * A[2, 0] - A[1, 0] * A[2, 2]
    c11 = A[0, 0] * A[2, 2] - A[0, 2] * A[2, 0]
    c12 = A[0, 2] * A[1, 0] - A[0, 0] * A[1, 2]
    c20 = A[1, 0] * A[2, 1] - A[1, 1] * A[2, 0]
    c21 = A[0, 1] * A[2, 0] - A[0, 0] * A[2, 1]
    c22 = A[0, 0] * A[1, 1] - A[0, 1] * A[1, 0]
    det = A[0, 0] * c00 + A[0, 1] * c10 + A[0, 2] * c20
    A[0, 0], A[0, 1], A[0, 2] = c00 / det, c01 / det, c02 / det
    A[1, 0], A[1, 1], A[1, 2] = c10 / det, c11 / det, c12 / det
    A[2, 0], A[2, 1], A[2, 2] = c20 / det, c21 / det, c22 / det



@numba.njit(cache=True, inline="always")
def _fan(n, V, dV, deriv, cells):
    """Cells of a clip polygon (itself or its fan)."""
    if n == 3:
        cells[0, 0] = 0
        cells[0, 1] = 1
        cells[0, 2] = 2
        return 1
    # element loops, not array expressions: an array assigned into a slice makes numba
    # compile its shape-mismatch message (string formatting, seconds of first-call JIT)
    for m in range(3):
        s = 0.0
        for k in range(n):
            s += V[k, m] / n
        V[n, m] = s
    if deriv:
        for m in range(dV.shape[1]):
            for j in range(dV.shape[2]):
                s = 0.0
                for k in range(n):
                    s += dV[k, m, j] / n
                dV[n, m, j] = s
    for k in range(n):
        cells[k, 0] = n
        cells[k, 1] = k
        cells[k, 2] = (k + 1) % n
    return n



@numba.njit(cache=True)
def _back_project_tri3(x, col, n0, xg, dxg, dplane, deriv, out, dout, N, dN, A, rhs):
    """Back projection of a point along n0 onto a tri3 facet: (xi, eta, alpha) and (when deriv) their derivative w.r.t. the pair coordinates."""
    k = 3
    out[0] = 1.0 / 3.0
    out[1] = 1.0 / 3.0
    out[2] = 0.0
    for _ in range(30):
        shape_tri3(out[:2], N, dN)
        r0 = out[2] * n0[0] - xg[0]
        r1 = out[2] * n0[1] - xg[1]
        r2 = out[2] * n0[2] - xg[2]
        for m in range(3):
            a0 = 0.0
            a1 = 0.0
            for a in range(k):
                a0 += dN[a, 0] * x[3 * a + m]
                a1 += dN[a, 1] * x[3 * a + m]
            A[m, 0] = a0
            A[m, 1] = a1
            A[m, 2] = n0[m]
        for a in range(k):
            r0 += N[a] * x[3 * a]
            r1 += N[a] * x[3 * a + 1]
            r2 += N[a] * x[3 * a + 2]
        _inverse3(A)
        step = 0.0
        for m in range(3):
            d = A[m, 0] * r0 + A[m, 1] * r1 + A[m, 2] * r2
            out[m] -= d
            step = max(step, abs(d))
        if step <= 1e-15:
            break
    if not deriv:
        return
    shape_tri3(out[:2], N, dN)
    for m in range(3):
        a0 = 0.0
        a1 = 0.0
        for a in range(k):
            a0 += dN[a, 0] * x[3 * a + m]
            a1 += dN[a, 1] * x[3 * a + m]
        A[m, 0] = a0
        A[m, 1] = a1
        A[m, 2] = n0[m]
    _inverse3(A)
    nc = dxg.shape[1]
    for m in range(3):
        for j in range(nc):
            rhs[m, j] = out[2] * dplane[3 + m, j] - dxg[m, j]
        for a in range(k):
            rhs[m, col + 3 * a + m] += N[a]
    for m in range(3):
        for j in range(nc):
            dout[m, j] = -(A[m, 0] * rhs[0, j] + A[m, 1] * rhs[1, j] + A[m, 2] * rhs[2, j])



@numba.njit(cache=True)
def _back_project_quad4(x, col, n0, xg, dxg, dplane, deriv, out, dout, N, dN, A, rhs):
    """Back projection of a point along n0 onto a quad4 facet: (xi, eta, alpha) and (when deriv) their derivative w.r.t. the pair coordinates."""
    k = 4
    out[0] = 0.0
    out[1] = 0.0
    out[2] = 0.0
    for _ in range(30):
        shape_quad4(out[:2], N, dN)
        r0 = out[2] * n0[0] - xg[0]
        r1 = out[2] * n0[1] - xg[1]
        r2 = out[2] * n0[2] - xg[2]
        for m in range(3):
            a0 = 0.0
            a1 = 0.0
            for a in range(k):
                a0 += dN[a, 0] * x[3 * a + m]
                a1 += dN[a, 1] * x[3 * a + m]
            A[m, 0] = a0
            A[m, 1] = a1
            A[m, 2] = n0[m]
        for a in range(k):
            r0 += N[a] * x[3 * a]
            r1 += N[a] * x[3 * a + 1]
            r2 += N[a] * x[3 * a + 2]
        _inverse3(A)
        step = 0.0
        for m in range(3):
            d = A[m, 0] * r0 + A[m, 1] * r1 + A[m, 2] * r2
            out[m] -= d
            step = max(step, abs(d))
        if step <= 1e-15:
            break
    if not deriv:
        return
    shape_quad4(out[:2], N, dN)
    for m in range(3):
        a0 = 0.0
        a1 = 0.0
        for a in range(k):
            a0 += dN[a, 0] * x[3 * a + m]
            a1 += dN[a, 1] * x[3 * a + m]
        A[m, 0] = a0
        A[m, 1] = a1
        A[m, 2] = n0[m]
    _inverse3(A)
    nc = dxg.shape[1]
    for m in range(3):
        for j in range(nc):
            rhs[m, j] = out[2] * dplane[3 + m, j] - dxg[m, j]
        for a in range(k):
            rhs[m, col + 3 * a + m] += N[a]
    for m in range(3):
        for j in range(nc):
            dout[m, j] = -(A[m, 0] * rhs[0, j] + A[m, 1] * rhs[1, j] + A[m, 2] * rhs[2, j])



@numba.njit(cache=True)
def _frame_tri3(x, n0, F):
    """F^-1 of a tri3 facet, F = [x_2 - x_1, x_3 - x_1, n0]."""
    for m in range(3):
        F[m, 0] = x[3 + m] - x[m]
        F[m, 1] = x[6 + m] - x[m]
        F[m, 2] = n0[m]
    _inverse3(F)



@numba.njit(cache=True)
def _point_tri3(x, n0, F, xg, out, N, dN, A):
    """(xi, eta, alpha) = F^-1 (xg - x_1) on a tri3 facet."""
    r0 = xg[0] - x[0]
    r1 = xg[1] - x[1]
    r2 = xg[2] - x[2]
    for m in range(3):
        out[m] = F[m, 0] * r0 + F[m, 1] * r1 + F[m, 2] * r2



@numba.njit(cache=True)
def _frame_quad4(x, n0, F):
    """No frame on a quad4 facet (not affine)."""
    pass



@numba.njit(cache=True)
def _point_quad4(x, n0, F, xg, out, N, dN, A):
    """(xi, eta, alpha) of xg on a quad4 facet, by Newton."""
    # without derivatives the back projection reads none of dxg, dplane, dout and rhs;
    # the work matrix A stands in for them
    _back_project_quad4(x, 0, n0, xg, A, A, False, out, A, N, dN, A, A)



@numba.njit(cache=True, inline="always")
def _clip_vertices_tri3_tri3(xs, xm, n, kind, va, vb, c, dplane, deriv, V, dV, w3):
    """Clip-polygon vertices of a tri3 slave / tri3 master pair on the auxiliary plane and (when deriv) their derivatives."""
    ks = 3
    km = 3
    nc = 3 * (ks + km)
    p, dp, P4, dP4, vin, X, dX = w3
    n0 = c[3:6]
    for k in range(n):
        kd = kind[k]
        if kd == 2:
            # crossing of slave edge (a, a+1) with master edge (b, b+1)
            ends = ((0, va[k]), (0, (va[k] + 1) % ks), (1, vb[k]), (1, (vb[k] + 1) % km))
        else:
            ends = ((kd, va[k]), (0, 0), (0, 0), (0, 0))
        nend = 4 if kd == 2 else 1
        for e in range(nend):
            side, node = ends[e]
            if side == 0:
                x = xs[3 * node : 3 * node + 3]
                col = 3 * node
            else:
                x = xm[3 * node : 3 * node + 3]
                col = 3 * ks + 3 * node
            if not deriv:
                project_on_plane_val(x, c, p)
                for m in range(3):
                    P4[e, m] = p[m]
                continue
            project_on_plane(x, c, p, dp)
            for m in range(3):
                P4[e, m] = p[m]
            for r in range(3):
                for j in range(nc):
                    s = 0.0
                    for m in range(6):
                        s += dp[r, 3 + m] * dplane[m, j]
                    dP4[e, r, j] = s
                for m in range(3):
                    dP4[e, r, col + m] += dp[r, m]
        if kd != 2:
            for r in range(3):
                V[k, r] = P4[0, r]
                if deriv:
                    for j in range(nc):
                        dV[k, r, j] = dP4[0, r, j]
            continue
        for e in range(4):
            for m in range(3):
                vin[3 * e + m] = P4[e, m]
        for m in range(3):
            vin[12 + m] = n0[m]
        if not deriv:
            edge_crossing_val(vin, X)
            for m in range(3):
                V[k, m] = X[m]
            continue
        edge_crossing(vin, X, dX)
        for m in range(3):
            V[k, m] = X[m]
        for r in range(3):
            for j in range(nc):
                s = 0.0
                for e in range(4):
                    for m in range(3):
                        s += dX[r, 3 * e + m] * dP4[e, m, j]
                for m in range(3):
                    s += dX[r, 12 + m] * dplane[3 + m, j]
                dV[k, r, j] = s



@numba.njit(cache=True, nogil=True)
def pair_moments_tri3_tri3(xs, xm, nvert, kind, va, vb, gp, gw, need, val, jac):
    """Moments Me, De, Q of the tri3 slave / tri3 master pairs with need[i] on their clip polygons (val: (n, nv)) and their derivatives w.r.t. the 3 (ks + km) facet coordinates (jac: (n, nv, nc)); other rows untouched."""
    ks = 3
    km = 3
    nc = 3 * (ks + km)
    nv = ks * ks + ks + ks * 3
    c = np.empty(6)
    dcs = np.empty((6, 3 * ks))
    dplane = np.zeros((6, nc))
    V = np.empty((9, 3))
    dV = np.empty((9, 3, nc))
    # work arrays of the clip vertices: p, dp, P4, dP4, vin, X, dX
    w3 = (np.empty(3), np.empty((3, 9)), np.empty((4, 3)), np.empty((4, 3, nc)), np.empty(15),
          np.empty(3), np.empty((3, 15)))  # fmt: skip
    cv = np.empty(12)
    Jc = np.empty(1)
    dJc = np.empty((1, 9))
    dJ = np.empty(nc)
    xg = np.empty(3)
    dxg = np.empty((3, nc))
    xis = np.empty(3)
    dxis = np.empty((3, nc))
    xim = np.empty(3)
    dxim = np.empty((3, nc))
    qv = np.empty((9, 4))
    dqv = np.empty((9, 4, nc))
    E = np.empty((9, nv, 4))
    S = np.empty(nv)
    Ns = np.empty(ks)
    dNs = np.empty((ks, 2))
    Nm = np.empty(km)
    dNm = np.empty((km, 2))
    q = np.empty(5)
    pv = np.empty(nv)
    dpv = np.empty((nv, 5))
    cells = np.empty((8, 3), np.int64)
    Aw = np.empty((3, 3))
    rhs = np.empty((3, nc))
    for i in range(xs.shape[0]):
        if not need[i]:
            continue
        val[i] = 0.0
        jac[i] = 0.0
        n = nvert[i]
        if n < 3:
            continue
        plane_tri3(xs[i], c, dcs)
        dplane[:] = 0.0
        for m in range(dcs.shape[0]):
            for j in range(3 * ks):
                dplane[m, j] = dcs[m, j]
        n0 = c[3:6]
        _clip_vertices_tri3_tri3(
            xs[i], xm[i], n, kind[i], va[i], vb[i], c, dplane, True, V, dV, w3
        )
        ncell = _fan(n, V, dV, True, cells)
        if True:
            # parametric coordinates of the polygon vertices and the centroid on both
            # facets and their derivatives; a Gauss point takes their barycentric mean
            nvtx = n if n == 3 else n + 1
            for v in range(nvtx):
                _back_project_tri3(
                    xs[i], 0, n0, V[v], dV[v], dplane, True, xis, dxis, Ns, dNs, Aw, rhs
                )
                _back_project_tri3(
                    xm[i], 3 * ks, n0, V[v], dV[v], dplane, True, xim, dxim, Nm, dNm, Aw, rhs
                )
                qv[v, 0] = xis[0]
                qv[v, 1] = xis[1]
                qv[v, 2] = xim[0]
                qv[v, 3] = xim[1]
                for j in range(nc):
                    dqv[v, 0, j] = dxis[0, j]
                    dqv[v, 1, j] = dxis[1, j]
                    dqv[v, 2, j] = dxim[0, j]
                    dqv[v, 3, j] = dxim[1, j]
                E[v] = 0.0
        for ce in range(ncell):
            for a in range(3):
                for m in range(3):
                    cv[3 * a + m] = V[cells[ce, a], m]
            for m in range(3):
                cv[9 + m] = n0[m]
            cell_jacobian(cv, Jc, dJc)
            for j in range(nc):
                s = 0.0
                for a in range(3):
                    for m in range(3):
                        s += dJc[0, 3 * a + m] * dV[cells[ce, a], m, j]
                dJ[j] = s
            S[:] = 0.0
            for g in range(gw.shape[0]):
                z = (1.0 - gp[g, 0] - gp[g, 1], gp[g, 0], gp[g, 1])
                if True:
                    for m in range(4):
                        q[m] = 0.0
                        for a in range(3):
                            q[m] += z[a] * qv[cells[ce, a], m]
                    q[4] = gw[g] * Jc[0]
                    point_moments_tri3_tri3(q, pv, dpv)
                    for r in range(nv):
                        val[i, r] += pv[r]
                        S[r] += dpv[r, 4] * gw[g]
                        for a in range(3):
                            for m in range(4):
                                E[cells[ce, a], r, m] += z[a] * dpv[r, m]
                    continue
                for m in range(3):
                    xg[m] = 0.0
                    for a in range(3):
                        xg[m] += z[a] * V[cells[ce, a], m]
                    for j in range(nc):
                        s = 0.0
                        for a in range(3):
                            s += z[a] * dV[cells[ce, a], m, j]
                        dxg[m, j] = s
                _back_project_tri3(xs[i], 0, n0, xg, dxg, dplane, True, xis, dxis, Ns, dNs, Aw, rhs)
                _back_project_tri3(
                    xm[i], 3 * ks, n0, xg, dxg, dplane, True, xim, dxim, Nm, dNm, Aw, rhs
                )
                q[0] = xis[0]
                q[1] = xis[1]
                q[2] = xim[0]
                q[3] = xim[1]
                q[4] = gw[g] * Jc[0]
                point_moments_tri3_tri3(q, pv, dpv)
                for r in range(nv):
                    val[i, r] += pv[r]
                    for j in range(nc):
                        jac[i, r, j] += (
                            dpv[r, 0] * dxis[0, j] + dpv[r, 1] * dxis[1, j]
                            + dpv[r, 2] * dxim[0, j] + dpv[r, 3] * dxim[1, j]
                            + dpv[r, 4] * gw[g] * dJ[j]
                        )  # fmt: skip
            if True:
                for r in range(nv):
                    for j in range(nc):
                        jac[i, r, j] += S[r] * dJ[j]
        if True:
            for v in range(nvtx):
                for r in range(nv):
                    for j in range(nc):
                        jac[i, r, j] += (
                            E[v, r, 0] * dqv[v, 0, j] + E[v, r, 1] * dqv[v, 1, j]
                            + E[v, r, 2] * dqv[v, 2, j] + E[v, r, 3] * dqv[v, 3, j]
                        )  # fmt: skip



@numba.njit(cache=True, nogil=True)
def pair_values_tri3_tri3(xs, xm, nvert, kind, va, vb, gp, gw, skip, val):
    """Moments Me, De, Q of the tri3 slave / tri3 master pairs with skip[i] False (val: (n, nv); other rows untouched), without derivatives."""
    ks = 3
    km = 3
    nv = ks * ks + ks + ks * 3
    c = np.empty(6)
    V = np.empty((9, 3))
    # work arrays of the clip vertices (derivative slots of size one, never written)
    w3 = (np.empty(3), np.empty((3, 1)), np.empty((4, 3)), np.empty((4, 3, 1)), np.empty(15),
          np.empty(3), np.empty((3, 1)))  # fmt: skip
    no_dplane = np.empty((6, 1))
    no_dV = np.empty((9, 3, 1))
    cv = np.empty(12)
    Jc = np.empty(1)
    xg = np.empty(3)
    xis = np.empty(3)
    xim = np.empty(3)
    Ns = np.empty(ks)
    dNs = np.empty((ks, 2))
    Nm = np.empty(km)
    dNm = np.empty((km, 2))
    Fs = np.empty((3, 3))
    Fm = np.empty((3, 3))
    q = np.empty(5)
    pv = np.empty(nv)
    cells = np.empty((8, 3), np.int64)
    Aw = np.empty((3, 3))
    for i in range(xs.shape[0]):
        if skip[i]:
            continue
        val[i] = 0.0
        n = nvert[i]
        if n < 3:
            continue
        plane_tri3_val(xs[i], c)
        n0 = c[3:6]
        _clip_vertices_tri3_tri3(
            xs[i], xm[i], n, kind[i], va[i], vb[i], c, no_dplane, False, V, no_dV, w3
        )
        ncell = _fan(n, V, no_dV, False, cells)
        _frame_tri3(xs[i], n0, Fs)
        _frame_tri3(xm[i], n0, Fm)
        for ce in range(ncell):
            for a in range(3):
                for m in range(3):
                    cv[3 * a + m] = V[cells[ce, a], m]
            for m in range(3):
                cv[9 + m] = n0[m]
            cell_jacobian_val(cv, Jc)
            for g in range(gw.shape[0]):
                z = (1.0 - gp[g, 0] - gp[g, 1], gp[g, 0], gp[g, 1])
                for m in range(3):
                    xg[m] = 0.0
                    for a in range(3):
                        xg[m] += z[a] * V[cells[ce, a], m]
                _point_tri3(xs[i], n0, Fs, xg, xis, Ns, dNs, Aw)
                _point_tri3(xm[i], n0, Fm, xg, xim, Nm, dNm, Aw)
                q[0] = xis[0]
                q[1] = xis[1]
                q[2] = xim[0]
                q[3] = xim[1]
                q[4] = gw[g] * Jc[0]
                point_moments_tri3_tri3_val(q, pv)
                for r in range(nv):
                    val[i, r] += pv[r]



@numba.njit(cache=True, inline="always")
def _clip_vertices_tri3_quad4(xs, xm, n, kind, va, vb, c, dplane, deriv, V, dV, w3):
    """Clip-polygon vertices of a tri3 slave / quad4 master pair on the auxiliary plane and (when deriv) their derivatives."""
    ks = 3
    km = 4
    nc = 3 * (ks + km)
    p, dp, P4, dP4, vin, X, dX = w3
    n0 = c[3:6]
    for k in range(n):
        kd = kind[k]
        if kd == 2:
            # crossing of slave edge (a, a+1) with master edge (b, b+1)
            ends = ((0, va[k]), (0, (va[k] + 1) % ks), (1, vb[k]), (1, (vb[k] + 1) % km))
        else:
            ends = ((kd, va[k]), (0, 0), (0, 0), (0, 0))
        nend = 4 if kd == 2 else 1
        for e in range(nend):
            side, node = ends[e]
            if side == 0:
                x = xs[3 * node : 3 * node + 3]
                col = 3 * node
            else:
                x = xm[3 * node : 3 * node + 3]
                col = 3 * ks + 3 * node
            if not deriv:
                project_on_plane_val(x, c, p)
                for m in range(3):
                    P4[e, m] = p[m]
                continue
            project_on_plane(x, c, p, dp)
            for m in range(3):
                P4[e, m] = p[m]
            for r in range(3):
                for j in range(nc):
                    s = 0.0
                    for m in range(6):
                        s += dp[r, 3 + m] * dplane[m, j]
                    dP4[e, r, j] = s
                for m in range(3):
                    dP4[e, r, col + m] += dp[r, m]
        if kd != 2:
            for r in range(3):
                V[k, r] = P4[0, r]
                if deriv:
                    for j in range(nc):
                        dV[k, r, j] = dP4[0, r, j]
            continue
        for e in range(4):
            for m in range(3):
                vin[3 * e + m] = P4[e, m]
        for m in range(3):
            vin[12 + m] = n0[m]
        if not deriv:
            edge_crossing_val(vin, X)
            for m in range(3):
                V[k, m] = X[m]
            continue
        edge_crossing(vin, X, dX)
        for m in range(3):
            V[k, m] = X[m]
        for r in range(3):
            for j in range(nc):
                s = 0.0
                for e in range(4):
                    for m in range(3):
                        s += dX[r, 3 * e + m] * dP4[e, m, j]
                for m in range(3):
                    s += dX[r, 12 + m] * dplane[3 + m, j]
                dV[k, r, j] = s



@numba.njit(cache=True, nogil=True)
def pair_moments_tri3_quad4(xs, xm, nvert, kind, va, vb, gp, gw, need, val, jac):
    """Moments Me, De, Q of the tri3 slave / quad4 master pairs with need[i] on their clip polygons (val: (n, nv)) and their derivatives w.r.t. the 3 (ks + km) facet coordinates (jac: (n, nv, nc)); other rows untouched."""
    ks = 3
    km = 4
    nc = 3 * (ks + km)
    nv = ks * ks + ks + ks * 4
    c = np.empty(6)
    dcs = np.empty((6, 3 * ks))
    dplane = np.zeros((6, nc))
    V = np.empty((9, 3))
    dV = np.empty((9, 3, nc))
    # work arrays of the clip vertices: p, dp, P4, dP4, vin, X, dX
    w3 = (np.empty(3), np.empty((3, 9)), np.empty((4, 3)), np.empty((4, 3, nc)), np.empty(15),
          np.empty(3), np.empty((3, 15)))  # fmt: skip
    cv = np.empty(12)
    Jc = np.empty(1)
    dJc = np.empty((1, 9))
    dJ = np.empty(nc)
    xg = np.empty(3)
    dxg = np.empty((3, nc))
    xis = np.empty(3)
    dxis = np.empty((3, nc))
    xim = np.empty(3)
    dxim = np.empty((3, nc))
    qv = np.empty((9, 4))
    dqv = np.empty((9, 4, nc))
    E = np.empty((9, nv, 4))
    S = np.empty(nv)
    Ns = np.empty(ks)
    dNs = np.empty((ks, 2))
    Nm = np.empty(km)
    dNm = np.empty((km, 2))
    q = np.empty(5)
    pv = np.empty(nv)
    dpv = np.empty((nv, 5))
    cells = np.empty((8, 3), np.int64)
    Aw = np.empty((3, 3))
    rhs = np.empty((3, nc))
    for i in range(xs.shape[0]):
        if not need[i]:
            continue
        val[i] = 0.0
        jac[i] = 0.0
        n = nvert[i]
        if n < 3:
            continue
        plane_tri3(xs[i], c, dcs)
        dplane[:] = 0.0
        for m in range(dcs.shape[0]):
            for j in range(3 * ks):
                dplane[m, j] = dcs[m, j]
        n0 = c[3:6]
        _clip_vertices_tri3_quad4(
            xs[i], xm[i], n, kind[i], va[i], vb[i], c, dplane, True, V, dV, w3
        )
        ncell = _fan(n, V, dV, True, cells)
        if False:
            # parametric coordinates of the polygon vertices and the centroid on both
            # facets and their derivatives; a Gauss point takes their barycentric mean
            nvtx = n if n == 3 else n + 1
            for v in range(nvtx):
                _back_project_tri3(
                    xs[i], 0, n0, V[v], dV[v], dplane, True, xis, dxis, Ns, dNs, Aw, rhs
                )
                _back_project_quad4(
                    xm[i], 3 * ks, n0, V[v], dV[v], dplane, True, xim, dxim, Nm, dNm, Aw, rhs
                )
                qv[v, 0] = xis[0]
                qv[v, 1] = xis[1]
                qv[v, 2] = xim[0]
                qv[v, 3] = xim[1]
                for j in range(nc):
                    dqv[v, 0, j] = dxis[0, j]
                    dqv[v, 1, j] = dxis[1, j]
                    dqv[v, 2, j] = dxim[0, j]
                    dqv[v, 3, j] = dxim[1, j]
                E[v] = 0.0
        for ce in range(ncell):
            for a in range(3):
                for m in range(3):
                    cv[3 * a + m] = V[cells[ce, a], m]
            for m in range(3):
                cv[9 + m] = n0[m]
            cell_jacobian(cv, Jc, dJc)
            for j in range(nc):
                s = 0.0
                for a in range(3):
                    for m in range(3):
                        s += dJc[0, 3 * a + m] * dV[cells[ce, a], m, j]
                dJ[j] = s
            S[:] = 0.0
            for g in range(gw.shape[0]):
                z = (1.0 - gp[g, 0] - gp[g, 1], gp[g, 0], gp[g, 1])
                if False:
                    for m in range(4):
                        q[m] = 0.0
                        for a in range(3):
                            q[m] += z[a] * qv[cells[ce, a], m]
                    q[4] = gw[g] * Jc[0]
                    point_moments_tri3_quad4(q, pv, dpv)
                    for r in range(nv):
                        val[i, r] += pv[r]
                        S[r] += dpv[r, 4] * gw[g]
                        for a in range(3):
                            for m in range(4):
                                E[cells[ce, a], r, m] += z[a] * dpv[r, m]
                    continue
                for m in range(3):
                    xg[m] = 0.0
                    for a in range(3):
                        xg[m] += z[a] * V[cells[ce, a], m]
                    for j in range(nc):
                        s = 0.0
                        for a in range(3):
                            s += z[a] * dV[cells[ce, a], m, j]
                        dxg[m, j] = s
                _back_project_tri3(xs[i], 0, n0, xg, dxg, dplane, True, xis, dxis, Ns, dNs, Aw, rhs)
                _back_project_quad4(
                    xm[i], 3 * ks, n0, xg, dxg, dplane, True, xim, dxim, Nm, dNm, Aw, rhs
                )
                q[0] = xis[0]
                q[1] = xis[1]
                q[2] = xim[0]
                q[3] = xim[1]
                q[4] = gw[g] * Jc[0]
                point_moments_tri3_quad4(q, pv, dpv)
                for r in range(nv):
                    val[i, r] += pv[r]
                    for j in range(nc):
                        jac[i, r, j] += (
                            dpv[r, 0] * dxis[0, j] + dpv[r, 1] * dxis[1, j]
                            + dpv[r, 2] * dxim[0, j] + dpv[r, 3] * dxim[1, j]
                            + dpv[r, 4] * gw[g] * dJ[j]
                        )  # fmt: skip
            if False:
                for r in range(nv):
                    for j in range(nc):
                        jac[i, r, j] += S[r] * dJ[j]
        if False:
            for v in range(nvtx):
                for r in range(nv):
                    for j in range(nc):
                        jac[i, r, j] += (
                            E[v, r, 0] * dqv[v, 0, j] + E[v, r, 1] * dqv[v, 1, j]
                            + E[v, r, 2] * dqv[v, 2, j] + E[v, r, 3] * dqv[v, 3, j]
                        )  # fmt: skip



@numba.njit(cache=True, nogil=True)
def pair_values_tri3_quad4(xs, xm, nvert, kind, va, vb, gp, gw, skip, val):
    """Moments Me, De, Q of the tri3 slave / quad4 master pairs with skip[i] False (val: (n, nv); other rows untouched), without derivatives."""
    ks = 3
    km = 4
    nv = ks * ks + ks + ks * 4
    c = np.empty(6)
    V = np.empty((9, 3))
    # work arrays of the clip vertices (derivative slots of size one, never written)
    w3 = (np.empty(3), np.empty((3, 1)), np.empty((4, 3)), np.empty((4, 3, 1)), np.empty(15),
          np.empty(3), np.empty((3, 1)))  # fmt: skip
    no_dplane = np.empty((6, 1))
    no_dV = np.empty((9, 3, 1))
    cv = np.empty(12)
    Jc = np.empty(1)
    xg = np.empty(3)
    xis = np.empty(3)
    xim = np.empty(3)
    Ns = np.empty(ks)
    dNs = np.empty((ks, 2))
    Nm = np.empty(km)
    dNm = np.empty((km, 2))
    Fs = np.empty((3, 3))
    Fm = np.empty((3, 3))
    q = np.empty(5)
    pv = np.empty(nv)
    cells = np.empty((8, 3), np.int64)
    Aw = np.empty((3, 3))
    for i in range(xs.shape[0]):
        if skip[i]:
            continue
        val[i] = 0.0
        n = nvert[i]
        if n < 3:
            continue
        plane_tri3_val(xs[i], c)
        n0 = c[3:6]
        _clip_vertices_tri3_quad4(
            xs[i], xm[i], n, kind[i], va[i], vb[i], c, no_dplane, False, V, no_dV, w3
        )
        ncell = _fan(n, V, no_dV, False, cells)
        _frame_tri3(xs[i], n0, Fs)
        _frame_quad4(xm[i], n0, Fm)
        for ce in range(ncell):
            for a in range(3):
                for m in range(3):
                    cv[3 * a + m] = V[cells[ce, a], m]
            for m in range(3):
                cv[9 + m] = n0[m]
            cell_jacobian_val(cv, Jc)
            for g in range(gw.shape[0]):
                z = (1.0 - gp[g, 0] - gp[g, 1], gp[g, 0], gp[g, 1])
                for m in range(3):
                    xg[m] = 0.0
                    for a in range(3):
                        xg[m] += z[a] * V[cells[ce, a], m]
                _point_tri3(xs[i], n0, Fs, xg, xis, Ns, dNs, Aw)
                _point_quad4(xm[i], n0, Fm, xg, xim, Nm, dNm, Aw)
                q[0] = xis[0]
                q[1] = xis[1]
                q[2] = xim[0]
                q[3] = xim[1]
                q[4] = gw[g] * Jc[0]
                point_moments_tri3_quad4_val(q, pv)
                for r in range(nv):
                    val[i, r] += pv[r]



@numba.njit(cache=True, inline="always")
def _clip_vertices_quad4_tri3(xs, xm, n, kind, va, vb, c, dplane, deriv, V, dV, w3):
    """Clip-polygon vertices of a quad4 slave / tri3 master pair on the auxiliary plane and (when deriv) their derivatives."""
    ks = 4
    km = 3
    nc = 3 * (ks + km)
    p, dp, P4, dP4, vin, X, dX = w3
    n0 = c[3:6]
    for k in range(n):
        kd = kind[k]
        if kd == 2:
            # crossing of slave edge (a, a+1) with master edge (b, b+1)
            ends = ((0, va[k]), (0, (va[k] + 1) % ks), (1, vb[k]), (1, (vb[k] + 1) % km))
        else:
            ends = ((kd, va[k]), (0, 0), (0, 0), (0, 0))
        nend = 4 if kd == 2 else 1
        for e in range(nend):
            side, node = ends[e]
            if side == 0:
                x = xs[3 * node : 3 * node + 3]
                col = 3 * node
            else:
                x = xm[3 * node : 3 * node + 3]
                col = 3 * ks + 3 * node
            if not deriv:
                project_on_plane_val(x, c, p)
                for m in range(3):
                    P4[e, m] = p[m]
                continue
            project_on_plane(x, c, p, dp)
            for m in range(3):
                P4[e, m] = p[m]
            for r in range(3):
                for j in range(nc):
                    s = 0.0
                    for m in range(6):
                        s += dp[r, 3 + m] * dplane[m, j]
                    dP4[e, r, j] = s
                for m in range(3):
                    dP4[e, r, col + m] += dp[r, m]
        if kd != 2:
            for r in range(3):
                V[k, r] = P4[0, r]
                if deriv:
                    for j in range(nc):
                        dV[k, r, j] = dP4[0, r, j]
            continue
        for e in range(4):
            for m in range(3):
                vin[3 * e + m] = P4[e, m]
        for m in range(3):
            vin[12 + m] = n0[m]
        if not deriv:
            edge_crossing_val(vin, X)
            for m in range(3):
                V[k, m] = X[m]
            continue
        edge_crossing(vin, X, dX)
        for m in range(3):
            V[k, m] = X[m]
        for r in range(3):
            for j in range(nc):
                s = 0.0
                for e in range(4):
                    for m in range(3):
                        s += dX[r, 3 * e + m] * dP4[e, m, j]
                for m in range(3):
                    s += dX[r, 12 + m] * dplane[3 + m, j]
                dV[k, r, j] = s



@numba.njit(cache=True, nogil=True)
def pair_moments_quad4_tri3(xs, xm, nvert, kind, va, vb, gp, gw, need, val, jac):
    """Moments Me, De, Q of the quad4 slave / tri3 master pairs with need[i] on their clip polygons (val: (n, nv)) and their derivatives w.r.t. the 3 (ks + km) facet coordinates (jac: (n, nv, nc)); other rows untouched."""
    ks = 4
    km = 3
    nc = 3 * (ks + km)
    nv = ks * ks + ks + ks * 3
    c = np.empty(6)
    dcs = np.empty((6, 3 * ks))
    dplane = np.zeros((6, nc))
    V = np.empty((9, 3))
    dV = np.empty((9, 3, nc))
    # work arrays of the clip vertices: p, dp, P4, dP4, vin, X, dX
    w3 = (np.empty(3), np.empty((3, 9)), np.empty((4, 3)), np.empty((4, 3, nc)), np.empty(15),
          np.empty(3), np.empty((3, 15)))  # fmt: skip
    cv = np.empty(12)
    Jc = np.empty(1)
    dJc = np.empty((1, 9))
    dJ = np.empty(nc)
    xg = np.empty(3)
    dxg = np.empty((3, nc))
    xis = np.empty(3)
    dxis = np.empty((3, nc))
    xim = np.empty(3)
    dxim = np.empty((3, nc))
    qv = np.empty((9, 4))
    dqv = np.empty((9, 4, nc))
    E = np.empty((9, nv, 4))
    S = np.empty(nv)
    Ns = np.empty(ks)
    dNs = np.empty((ks, 2))
    Nm = np.empty(km)
    dNm = np.empty((km, 2))
    q = np.empty(5)
    pv = np.empty(nv)
    dpv = np.empty((nv, 5))
    cells = np.empty((8, 3), np.int64)
    Aw = np.empty((3, 3))
    rhs = np.empty((3, nc))
    for i in range(xs.shape[0]):
        if not need[i]:
            continue
        val[i] = 0.0
        jac[i] = 0.0
        n = nvert[i]
        if n < 3:
            continue
        plane_quad4(xs[i], c, dcs)
        dplane[:] = 0.0
        for m in range(dcs.shape[0]):
            for j in range(3 * ks):
                dplane[m, j] = dcs[m, j]
        n0 = c[3:6]
        _clip_vertices_quad4_tri3(
            xs[i], xm[i], n, kind[i], va[i], vb[i], c, dplane, True, V, dV, w3
        )
        ncell = _fan(n, V, dV, True, cells)
        if False:
            # parametric coordinates of the polygon vertices and the centroid on both
            # facets and their derivatives; a Gauss point takes their barycentric mean
            nvtx = n if n == 3 else n + 1
            for v in range(nvtx):
                _back_project_quad4(
                    xs[i], 0, n0, V[v], dV[v], dplane, True, xis, dxis, Ns, dNs, Aw, rhs
                )
                _back_project_tri3(
                    xm[i], 3 * ks, n0, V[v], dV[v], dplane, True, xim, dxim, Nm, dNm, Aw, rhs
                )
                qv[v, 0] = xis[0]
                qv[v, 1] = xis[1]
                qv[v, 2] = xim[0]
                qv[v, 3] = xim[1]
                for j in range(nc):
                    dqv[v, 0, j] = dxis[0, j]
                    dqv[v, 1, j] = dxis[1, j]
                    dqv[v, 2, j] = dxim[0, j]
                    dqv[v, 3, j] = dxim[1, j]
                E[v] = 0.0
        for ce in range(ncell):
            for a in range(3):
                for m in range(3):
                    cv[3 * a + m] = V[cells[ce, a], m]
            for m in range(3):
                cv[9 + m] = n0[m]
            cell_jacobian(cv, Jc, dJc)
            for j in range(nc):
                s = 0.0
                for a in range(3):
                    for m in range(3):
                        s += dJc[0, 3 * a + m] * dV[cells[ce, a], m, j]
                dJ[j] = s
            S[:] = 0.0
            for g in range(gw.shape[0]):
                z = (1.0 - gp[g, 0] - gp[g, 1], gp[g, 0], gp[g, 1])
                if False:
                    for m in range(4):
                        q[m] = 0.0
                        for a in range(3):
                            q[m] += z[a] * qv[cells[ce, a], m]
                    q[4] = gw[g] * Jc[0]
                    point_moments_quad4_tri3(q, pv, dpv)
                    for r in range(nv):
                        val[i, r] += pv[r]
                        S[r] += dpv[r, 4] * gw[g]
                        for a in range(3):
                            for m in range(4):
                                E[cells[ce, a], r, m] += z[a] * dpv[r, m]
                    continue
                for m in range(3):
                    xg[m] = 0.0
                    for a in range(3):
                        xg[m] += z[a] * V[cells[ce, a], m]
                    for j in range(nc):
                        s = 0.0
                        for a in range(3):
                            s += z[a] * dV[cells[ce, a], m, j]
                        dxg[m, j] = s
                _back_project_quad4(xs[i], 0, n0, xg, dxg, dplane, True, xis, dxis, Ns, dNs, Aw, rhs)
                _back_project_tri3(
                    xm[i], 3 * ks, n0, xg, dxg, dplane, True, xim, dxim, Nm, dNm, Aw, rhs
                )
                q[0] = xis[0]
                q[1] = xis[1]
                q[2] = xim[0]
                q[3] = xim[1]
                q[4] = gw[g] * Jc[0]
                point_moments_quad4_tri3(q, pv, dpv)
                for r in range(nv):
                    val[i, r] += pv[r]
                    for j in range(nc):
                        jac[i, r, j] += (
                            dpv[r, 0] * dxis[0, j] + dpv[r, 1] * dxis[1, j]
                            + dpv[r, 2] * dxim[0, j] + dpv[r, 3] * dxim[1, j]
                            + dpv[r, 4] * gw[g] * dJ[j]
                        )  # fmt: skip
            if False:
                for r in range(nv):
                    for j in range(nc):
                        jac[i, r, j] += S[r] * dJ[j]
        if False:
            for v in range(nvtx):
                for r in range(nv):
                    for j in range(nc):
                        jac[i, r, j] += (
                            E[v, r, 0] * dqv[v, 0, j] + E[v, r, 1] * dqv[v, 1, j]
                            + E[v, r, 2] * dqv[v, 2, j] + E[v, r, 3] * dqv[v, 3, j]
                        )  # fmt: skip



@numba.njit(cache=True, nogil=True)
def pair_values_quad4_tri3(xs, xm, nvert, kind, va, vb, gp, gw, skip, val):
    """Moments Me, De, Q of the quad4 slave / tri3 master pairs with skip[i] False (val: (n, nv); other rows untouched), without derivatives."""
    ks = 4
    km = 3
    nv = ks * ks + ks + ks * 3
    c = np.empty(6)
    V = np.empty((9, 3))
    # work arrays of the clip vertices (derivative slots of size one, never written)
    w3 = (np.empty(3), np.empty((3, 1)), np.empty((4, 3)), np.empty((4, 3, 1)), np.empty(15),
          np.empty(3), np.empty((3, 1)))  # fmt: skip
    no_dplane = np.empty((6, 1))
    no_dV = np.empty((9, 3, 1))
    cv = np.empty(12)
    Jc = np.empty(1)
    xg = np.empty(3)
    xis = np.empty(3)
    xim = np.empty(3)
    Ns = np.empty(ks)
    dNs = np.empty((ks, 2))
    Nm = np.empty(km)
    dNm = np.empty((km, 2))
    Fs = np.empty((3, 3))
    Fm = np.empty((3, 3))
    q = np.empty(5)
    pv = np.empty(nv)
    cells = np.empty((8, 3), np.int64)
    Aw = np.empty((3, 3))
    for i in range(xs.shape[0]):
        if skip[i]:
            continue
        val[i] = 0.0
        n = nvert[i]
        if n < 3:
            continue
        plane_quad4_val(xs[i], c)
        n0 = c[3:6]
        _clip_vertices_quad4_tri3(
            xs[i], xm[i], n, kind[i], va[i], vb[i], c, no_dplane, False, V, no_dV, w3
        )
        ncell = _fan(n, V, no_dV, False, cells)
        _frame_quad4(xs[i], n0, Fs)
        _frame_tri3(xm[i], n0, Fm)
        for ce in range(ncell):
            for a in range(3):
                for m in range(3):
                    cv[3 * a + m] = V[cells[ce, a], m]
            for m in range(3):
                cv[9 + m] = n0[m]
            cell_jacobian_val(cv, Jc)
            for g in range(gw.shape[0]):
                z = (1.0 - gp[g, 0] - gp[g, 1], gp[g, 0], gp[g, 1])
                for m in range(3):
                    xg[m] = 0.0
                    for a in range(3):
                        xg[m] += z[a] * V[cells[ce, a], m]
                _point_quad4(xs[i], n0, Fs, xg, xis, Ns, dNs, Aw)
                _point_tri3(xm[i], n0, Fm, xg, xim, Nm, dNm, Aw)
                q[0] = xis[0]
                q[1] = xis[1]
                q[2] = xim[0]
                q[3] = xim[1]
                q[4] = gw[g] * Jc[0]
                point_moments_quad4_tri3_val(q, pv)
                for r in range(nv):
                    val[i, r] += pv[r]



@numba.njit(cache=True, inline="always")
def _clip_vertices_quad4_quad4(xs, xm, n, kind, va, vb, c, dplane, deriv, V, dV, w3):
    """Clip-polygon vertices of a quad4 slave / quad4 master pair on the auxiliary plane and (when deriv) their derivatives."""
    ks = 4
    km = 4
    nc = 3 * (ks + km)
    p, dp, P4, dP4, vin, X, dX = w3
    n0 = c[3:6]
    for k in range(n):
        kd = kind[k]
        if kd == 2:
            # crossing of slave edge (a, a+1) with master edge (b, b+1)
            ends = ((0, va[k]), (0, (va[k] + 1) % ks), (1, vb[k]), (1, (vb[k] + 1) % km))
        else:
            ends = ((kd, va[k]), (0, 0), (0, 0), (0, 0))
        nend = 4 if kd == 2 else 1
        for e in range(nend):
            side, node = ends[e]
            if side == 0:
                x = xs[3 * node : 3 * node + 3]
                col = 3 * node
            else:
                x = xm[3 * node : 3 * node + 3]
                col = 3 * ks + 3 * node
            if not deriv:
                project_on_plane_val(x, c, p)
                for m in range(3):
                    P4[e, m] = p[m]
                continue
            project_on_plane(x, c, p, dp)
            for m in range(3):
                P4[e, m] = p[m]
            for r in range(3):
                for j in range(nc):
                    s = 0.0
                    for m in range(6):
                        s += dp[r, 3 + m] * dplane[m, j]
                    dP4[e, r, j] = s
                for m in range(3):
                    dP4[e, r, col + m] += dp[r, m]
        if kd != 2:
            for r in range(3):
                V[k, r] = P4[0, r]
                if deriv:
                    for j in range(nc):
                        dV[k, r, j] = dP4[0, r, j]
            continue
        for e in range(4):
            for m in range(3):
                vin[3 * e + m] = P4[e, m]
        for m in range(3):
            vin[12 + m] = n0[m]
        if not deriv:
            edge_crossing_val(vin, X)
            for m in range(3):
                V[k, m] = X[m]
            continue
        edge_crossing(vin, X, dX)
        for m in range(3):
            V[k, m] = X[m]
        for r in range(3):
            for j in range(nc):
                s = 0.0
                for e in range(4):
                    for m in range(3):
                        s += dX[r, 3 * e + m] * dP4[e, m, j]
                for m in range(3):
                    s += dX[r, 12 + m] * dplane[3 + m, j]
                dV[k, r, j] = s



@numba.njit(cache=True, nogil=True)
def pair_moments_quad4_quad4(xs, xm, nvert, kind, va, vb, gp, gw, need, val, jac):
    """Moments Me, De, Q of the quad4 slave / quad4 master pairs with need[i] on their clip polygons (val: (n, nv)) and their derivatives w.r.t. the 3 (ks + km) facet coordinates (jac: (n, nv, nc)); other rows untouched."""
    ks = 4
    km = 4
    nc = 3 * (ks + km)
    nv = ks * ks + ks + ks * 4
    c = np.empty(6)
    dcs = np.empty((6, 3 * ks))
    dplane = np.zeros((6, nc))
    V = np.empty((9, 3))
    dV = np.empty((9, 3, nc))
    # work arrays of the clip vertices: p, dp, P4, dP4, vin, X, dX
    w3 = (np.empty(3), np.empty((3, 9)), np.empty((4, 3)), np.empty((4, 3, nc)), np.empty(15),
          np.empty(3), np.empty((3, 15)))  # fmt: skip
    cv = np.empty(12)
    Jc = np.empty(1)
    dJc = np.empty((1, 9))
    dJ = np.empty(nc)
    xg = np.empty(3)
    dxg = np.empty((3, nc))
    xis = np.empty(3)
    dxis = np.empty((3, nc))
    xim = np.empty(3)
    dxim = np.empty((3, nc))
    qv = np.empty((9, 4))
    dqv = np.empty((9, 4, nc))
    E = np.empty((9, nv, 4))
    S = np.empty(nv)
    Ns = np.empty(ks)
    dNs = np.empty((ks, 2))
    Nm = np.empty(km)
    dNm = np.empty((km, 2))
    q = np.empty(5)
    pv = np.empty(nv)
    dpv = np.empty((nv, 5))
    cells = np.empty((8, 3), np.int64)
    Aw = np.empty((3, 3))
    rhs = np.empty((3, nc))
    for i in range(xs.shape[0]):
        if not need[i]:
            continue
        val[i] = 0.0
        jac[i] = 0.0
        n = nvert[i]
        if n < 3:
            continue
        plane_quad4(xs[i], c, dcs)
        dplane[:] = 0.0
        for m in range(dcs.shape[0]):
            for j in range(3 * ks):
                dplane[m, j] = dcs[m, j]
        n0 = c[3:6]
        _clip_vertices_quad4_quad4(
            xs[i], xm[i], n, kind[i], va[i], vb[i], c, dplane, True, V, dV, w3
        )
        ncell = _fan(n, V, dV, True, cells)
        if False:
            # parametric coordinates of the polygon vertices and the centroid on both
            # facets and their derivatives; a Gauss point takes their barycentric mean
            nvtx = n if n == 3 else n + 1
            for v in range(nvtx):
                _back_project_quad4(
                    xs[i], 0, n0, V[v], dV[v], dplane, True, xis, dxis, Ns, dNs, Aw, rhs
                )
                _back_project_quad4(
                    xm[i], 3 * ks, n0, V[v], dV[v], dplane, True, xim, dxim, Nm, dNm, Aw, rhs
                )
                qv[v, 0] = xis[0]
                qv[v, 1] = xis[1]
                qv[v, 2] = xim[0]
                qv[v, 3] = xim[1]
                for j in range(nc):
                    dqv[v, 0, j] = dxis[0, j]
                    dqv[v, 1, j] = dxis[1, j]
                    dqv[v, 2, j] = dxim[0, j]
                    dqv[v, 3, j] = dxim[1, j]
                E[v] = 0.0
        for ce in range(ncell):
            for a in range(3):
                for m in range(3):
                    cv[3 * a + m] = V[cells[ce, a], m]
            for m in range(3):
                cv[9 + m] = n0[m]
            cell_jacobian(cv, Jc, dJc)
            for j in range(nc):
                s = 0.0
                for a in range(3):
                    for m in range(3):
                        s += dJc[0, 3 * a + m] * dV[cells[ce, a], m, j]
                dJ[j] = s
            S[:] = 0.0
            for g in range(gw.shape[0]):
                z = (1.0 - gp[g, 0] - gp[g, 1], gp[g, 0], gp[g, 1])
                if False:
                    for m in range(4):
                        q[m] = 0.0
                        for a in range(3):
                            q[m] += z[a] * qv[cells[ce, a], m]
                    q[4] = gw[g] * Jc[0]
                    point_moments_quad4_quad4(q, pv, dpv)
                    for r in range(nv):
                        val[i, r] += pv[r]
                        S[r] += dpv[r, 4] * gw[g]
                        for a in range(3):
                            for m in range(4):
                                E[cells[ce, a], r, m] += z[a] * dpv[r, m]
                    continue
                for m in range(3):
                    xg[m] = 0.0
                    for a in range(3):
                        xg[m] += z[a] * V[cells[ce, a], m]
                    for j in range(nc):
                        s = 0.0
                        for a in range(3):
                            s += z[a] * dV[cells[ce, a], m, j]
                        dxg[m, j] = s
                _back_project_quad4(xs[i], 0, n0, xg, dxg, dplane, True, xis, dxis, Ns, dNs, Aw, rhs)
                _back_project_quad4(
                    xm[i], 3 * ks, n0, xg, dxg, dplane, True, xim, dxim, Nm, dNm, Aw, rhs
                )
                q[0] = xis[0]
                q[1] = xis[1]
                q[2] = xim[0]
                q[3] = xim[1]
                q[4] = gw[g] * Jc[0]
                point_moments_quad4_quad4(q, pv, dpv)
                for r in range(nv):
                    val[i, r] += pv[r]
                    for j in range(nc):
                        jac[i, r, j] += (
                            dpv[r, 0] * dxis[0, j] + dpv[r, 1] * dxis[1, j]
                            + dpv[r, 2] * dxim[0, j] + dpv[r, 3] * dxim[1, j]
                            + dpv[r, 4] * gw[g] * dJ[j]
                        )  # fmt: skip
            if False:
                for r in range(nv):
                    for j in range(nc):
                        jac[i, r, j] += S[r] * dJ[j]
        if False:
            for v in range(nvtx):
                for r in range(nv):
                    for j in range(nc):
                        jac[i, r, j] += (
                            E[v, r, 0] * dqv[v, 0, j] + E[v, r, 1] * dqv[v, 1, j]
                            + E[v, r, 2] * dqv[v, 2, j] + E[v, r, 3] * dqv[v, 3, j]
                        )  # fmt: skip



@numba.njit(cache=True, nogil=True)
def pair_values_quad4_quad4(xs, xm, nvert, kind, va, vb, gp, gw, skip, val):
    """Moments Me, De, Q of the quad4 slave / quad4 master pairs with skip[i] False (val: (n, nv); other rows untouched), without derivatives."""
    ks = 4
    km = 4
    nv = ks * ks + ks + ks * 4
    c = np.empty(6)
    V = np.empty((9, 3))
    # work arrays of the clip vertices (derivative slots of size one, never written)
    w3 = (np.empty(3), np.empty((3, 1)), np.empty((4, 3)), np.empty((4, 3, 1)), np.empty(15),
          np.empty(3), np.empty((3, 1)))  # fmt: skip
    no_dplane = np.empty((6, 1))
    no_dV = np.empty((9, 3, 1))
    cv = np.empty(12)
    Jc = np.empty(1)
    xg = np.empty(3)
    xis = np.empty(3)
    xim = np.empty(3)
    Ns = np.empty(ks)
    dNs = np.empty((ks, 2))
    Nm = np.empty(km)
    dNm = np.empty((km, 2))
    Fs = np.empty((3, 3))
    Fm = np.empty((3, 3))
    q = np.empty(5)
    pv = np.empty(nv)
    cells = np.empty((8, 3), np.int64)
    Aw = np.empty((3, 3))
    for i in range(xs.shape[0]):
        if skip[i]:
            continue
        val[i] = 0.0
        n = nvert[i]
        if n < 3:
            continue
        plane_quad4_val(xs[i], c)
        n0 = c[3:6]
        _clip_vertices_quad4_quad4(
            xs[i], xm[i], n, kind[i], va[i], vb[i], c, no_dplane, False, V, no_dV, w3
        )
        ncell = _fan(n, V, no_dV, False, cells)
        _frame_quad4(xs[i], n0, Fs)
        _frame_quad4(xm[i], n0, Fm)
        for ce in range(ncell):
            for a in range(3):
                for m in range(3):
                    cv[3 * a + m] = V[cells[ce, a], m]
            for m in range(3):
                cv[9 + m] = n0[m]
            cell_jacobian_val(cv, Jc)
            for g in range(gw.shape[0]):
                z = (1.0 - gp[g, 0] - gp[g, 1], gp[g, 0], gp[g, 1])
                for m in range(3):
                    xg[m] = 0.0
                    for a in range(3):
                        xg[m] += z[a] * V[cells[ce, a], m]
                _point_quad4(xs[i], n0, Fs, xg, xis, Ns, dNs, Aw)
                _point_quad4(xm[i], n0, Fm, xg, xim, Nm, dNm, Aw)
                q[0] = xis[0]
                q[1] = xis[1]
                q[2] = xim[0]
                q[3] = xim[1]
                q[4] = gw[g] * Jc[0]
                point_moments_quad4_quad4_val(q, pv)
                for r in range(nv):
                    val[i, r] += pv[r]

