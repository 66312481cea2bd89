"""Generated numba kernels: DO NOT EDIT.

Generator: codegen/generate_smooth_facet3.py
Command: python -m codegen.generate_smooth_facet3
sympy: 1.14.0
Generator source hash: 25792c34b1eb46f8
"""

# fmt: off
import math  # noqa: F401

import numba
import numpy as np

from mortar_contact.conditions._generated.mortar_facet3 import (  # noqa: F401
    _fan,
    cell_jacobian,
    cell_jacobian_val,
    plane_tri3,
    plane_tri3_val,
    _back_project_tri3,
    _frame_tri3,
    _point_tri3,
    _clip_vertices_tri3_tri3,
    _clip_vertices_tri3_quad4,
    plane_quad4,
    plane_quad4_val,
    _back_project_quad4,
    _frame_quad4,
    _point_quad4,
    _clip_vertices_quad4_tri3,
    _clip_vertices_quad4_quad4,
)

@numba.njit(cache=True)
def point_power_moments_tri3_tri3(q, val, dval):
    """Increments of Me (ks x ks), De (ks), R (ks x 6) at one point of a tri3 slave / tri3 master pair, w N_i N_k, w N_i, w N_i P_p, and their derivatives w.r.t. (xi_s, eta_s, xi_m, eta_m, w)."""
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
    t10 = mxi*t2
    t11 = meta*t2
    t12 = mxi**2
    t13 = meta**2
    t14 = mxi*t6
    t15 = meta*t6
    t16 = mxi*t9
    t17 = meta*t9
    t18 = w*(2*eta + 2*xi - 2)
    t19 = -t0*w
    t20 = -t19 - t6
    t21 = -t6
    t22 = t0*xi
    t23 = -t9
    t24 = -t19 - t9
    t25 = eta*t0
    t26 = eta*xi
    t27 = -w
    t28 = mxi*w
    t29 = -t28
    t30 = mxi*t0
    t31 = meta*w
    t32 = -t31
    t33 = t12*w
    t34 = -t33
    t35 = meta*t28
    t36 = -t35
    t37 = t13*w
    t38 = -t37
    t39 = mxi*xi
    t40 = eta*mxi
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
    dval[12, 2] = 0.0
    dval[12, 3] = 0.0
    dval[13, 3] = 0.0
    dval[14, 2] = 0.0
    dval[15, 3] = 0.0
    dval[17, 2] = 0.0
    dval[18, 1] = 0.0
    dval[18, 2] = 0.0
    dval[18, 3] = 0.0
    dval[19, 1] = 0.0
    dval[19, 3] = 0.0
    dval[20, 1] = 0.0
    dval[20, 2] = 0.0
    dval[21, 1] = 0.0
    dval[21, 3] = 0.0
    dval[22, 1] = 0.0
    dval[23, 1] = 0.0
    dval[23, 2] = 0.0
    dval[24, 0] = 0.0
    dval[24, 2] = 0.0
    dval[24, 3] = 0.0
    dval[25, 0] = 0.0
    dval[25, 3] = 0.0
    dval[26, 0] = 0.0
    dval[26, 2] = 0.0
    dval[27, 0] = 0.0
    dval[27, 3] = 0.0
    dval[28, 0] = 0.0
    dval[29, 0] = 0.0
    dval[29, 2] = 0.0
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
    val[12] = t2
    val[13] = t10
    val[14] = t11
    val[15] = t12*t2
    val[16] = meta*t10
    val[17] = t13*t2
    val[18] = t6
    val[19] = t14
    val[20] = t15
    val[21] = t12*t6
    val[22] = meta*t14
    val[23] = t13*t6
    val[24] = t9
    val[25] = t16
    val[26] = t17
    val[27] = t12*t9
    val[28] = meta*t16
    val[29] = t13*t9
    dval[0, 0] = t18
    dval[0, 1] = t18
    dval[0, 4] = t1
    dval[1, 0] = t20
    dval[1, 1] = t21
    dval[1, 4] = t22
    dval[2, 0] = t23
    dval[2, 1] = t24
    dval[2, 4] = t25
    dval[3, 0] = t20
    dval[3, 1] = t21
    dval[3, 4] = t22
    dval[4, 0] = 2*t6
    dval[4, 4] = t5
    dval[5, 0] = t9
    dval[5, 1] = t6
    dval[5, 4] = t26
    dval[6, 0] = t23
    dval[6, 1] = t24
    dval[6, 4] = t25
    dval[7, 0] = t9
    dval[7, 1] = t6
    dval[7, 4] = t26
    dval[8, 1] = 2*t9
    dval[8, 4] = t8
    dval[9, 0] = t27
    dval[9, 1] = t27
    dval[9, 4] = t0
    dval[10, 0] = w
    dval[10, 4] = xi
    dval[11, 1] = w
    dval[11, 4] = eta
    dval[12, 0] = t27
    dval[12, 1] = t27
    dval[12, 4] = t0
    dval[13, 0] = t29
    dval[13, 1] = t29
    dval[13, 2] = t2
    dval[13, 4] = t30
    dval[14, 0] = t32
    dval[14, 1] = t32
    dval[14, 3] = t2
    dval[14, 4] = meta*t0
    dval[15, 0] = t34
    dval[15, 1] = t34
    dval[15, 2] = 2*t10
    dval[15, 4] = t0*t12
    dval[16, 0] = t36
    dval[16, 1] = t36
    dval[16, 2] = t11
    dval[16, 3] = t10
    dval[16, 4] = meta*t30
    dval[17, 0] = t38
    dval[17, 1] = t38
    dval[17, 3] = 2*t11
    dval[17, 4] = t0*t13
    dval[18, 0] = w
    dval[18, 4] = xi
    dval[19, 0] = t28
    dval[19, 2] = t6
    dval[19, 4] = t39
    dval[20, 0] = t31
    dval[20, 3] = t6
    dval[20, 4] = meta*xi
    dval[21, 0] = t33
    dval[21, 2] = 2*t14
    dval[21, 4] = t12*xi
    dval[22, 0] = t35
    dval[22, 2] = t15
    dval[22, 3] = t14
    dval[22, 4] = meta*t39
    dval[23, 0] = t37
    dval[23, 3] = 2*t15
    dval[23, 4] = t13*xi
    dval[24, 1] = w
    dval[24, 4] = eta
    dval[25, 1] = t28
    dval[25, 2] = t9
    dval[25, 4] = t40
    dval[26, 1] = t31
    dval[26, 3] = t9
    dval[26, 4] = eta*meta
    dval[27, 1] = t33
    dval[27, 2] = 2*t16
    dval[27, 4] = eta*t12
    dval[28, 1] = t35
    dval[28, 2] = t17
    dval[28, 3] = t16
    dval[28, 4] = meta*t40
    dval[29, 1] = t37
    dval[29, 3] = 2*t17
    dval[29, 4] = eta*t13


@numba.njit(cache=True)
def point_power_moments_tri3_quad4(q, val, dval):
    """Increments of Me (ks x ks), De (ks), R (ks x 8) at one point of a tri3 slave / quad4 master pair, w N_i N_k, w N_i, w N_i P_p, and their derivatives w.r.t. (xi_s, eta_s, xi_m, eta_m, w)."""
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
    t10 = mxi*t2
    t11 = meta*t2
    t12 = mxi**2
    t13 = t12*t2
    t14 = meta*t10
    t15 = meta**2
    t16 = t15*t2
    t17 = mxi*t6
    t18 = meta*t6
    t19 = t12*t6
    t20 = meta*t17
    t21 = t15*t6
    t22 = mxi*t9
    t23 = meta*t9
    t24 = t12*t9
    t25 = meta*t22
    t26 = t15*t9
    t27 = w*(2*eta + 2*xi - 2)
    t28 = -t0*w
    t29 = -t28 - t6
    t30 = -t6
    t31 = t0*xi
    t32 = -t9
    t33 = -t28 - t9
    t34 = eta*t0
    t35 = eta*xi
    t36 = -w
    t37 = mxi*w
    t38 = -t37
    t39 = mxi*t0
    t40 = meta*w
    t41 = -t40
    t42 = meta*t0
    t43 = t12*w
    t44 = -t43
    t45 = meta*t37
    t46 = -t45
    t47 = t15*w
    t48 = -t47
    t49 = t12*t40
    t50 = -t49
    t51 = 2*t14
    t52 = t15*t37
    t53 = -t52
    t54 = mxi*xi
    t55 = meta*xi
    t56 = 2*t20
    t57 = eta*mxi
    t58 = eta*meta
    t59 = 2*t25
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
    dval[12, 2] = 0.0
    dval[12, 3] = 0.0
    dval[13, 3] = 0.0
    dval[14, 2] = 0.0
    dval[15, 3] = 0.0
    dval[17, 2] = 0.0
    dval[20, 1] = 0.0
    dval[20, 2] = 0.0
    dval[20, 3] = 0.0
    dval[21, 1] = 0.0
    dval[21, 3] = 0.0
    dval[22, 1] = 0.0
    dval[22, 2] = 0.0
    dval[23, 1] = 0.0
    dval[23, 3] = 0.0
    dval[24, 1] = 0.0
    dval[25, 1] = 0.0
    dval[25, 2] = 0.0
    dval[26, 1] = 0.0
    dval[27, 1] = 0.0
    dval[28, 0] = 0.0
    dval[28, 2] = 0.0
    dval[28, 3] = 0.0
    dval[29, 0] = 0.0
    dval[29, 3] = 0.0
    dval[30, 0] = 0.0
    dval[30, 2] = 0.0
    dval[31, 0] = 0.0
    dval[31, 3] = 0.0
    dval[32, 0] = 0.0
    dval[33, 0] = 0.0
    dval[33, 2] = 0.0
    dval[34, 0] = 0.0
    dval[35, 0] = 0.0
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
    val[12] = t2
    val[13] = t10
    val[14] = t11
    val[15] = t13
    val[16] = t14
    val[17] = t16
    val[18] = t11*t12
    val[19] = t10*t15
    val[20] = t6
    val[21] = t17
    val[22] = t18
    val[23] = t19
    val[24] = t20
    val[25] = t21
    val[26] = t12*t18
    val[27] = t15*t17
    val[28] = t9
    val[29] = t22
    val[30] = t23
    val[31] = t24
    val[32] = t25
    val[33] = t26
    val[34] = t12*t23
    val[35] = t15*t22
    dval[0, 0] = t27
    dval[0, 1] = t27
    dval[0, 4] = t1
    dval[1, 0] = t29
    dval[1, 1] = t30
    dval[1, 4] = t31
    dval[2, 0] = t32
    dval[2, 1] = t33
    dval[2, 4] = t34
    dval[3, 0] = t29
    dval[3, 1] = t30
    dval[3, 4] = t31
    dval[4, 0] = 2*t6
    dval[4, 4] = t5
    dval[5, 0] = t9
    dval[5, 1] = t6
    dval[5, 4] = t35
    dval[6, 0] = t32
    dval[6, 1] = t33
    dval[6, 4] = t34
    dval[7, 0] = t9
    dval[7, 1] = t6
    dval[7, 4] = t35
    dval[8, 1] = 2*t9
    dval[8, 4] = t8
    dval[9, 0] = t36
    dval[9, 1] = t36
    dval[9, 4] = t0
    dval[10, 0] = w
    dval[10, 4] = xi
    dval[11, 1] = w
    dval[11, 4] = eta
    dval[12, 0] = t36
    dval[12, 1] = t36
    dval[12, 4] = t0
    dval[13, 0] = t38
    dval[13, 1] = t38
    dval[13, 2] = t2
    dval[13, 4] = t39
    dval[14, 0] = t41
    dval[14, 1] = t41
    dval[14, 3] = t2
    dval[14, 4] = t42
    dval[15, 0] = t44
    dval[15, 1] = t44
    dval[15, 2] = 2*t10
    dval[15, 4] = t0*t12
    dval[16, 0] = t46
    dval[16, 1] = t46
    dval[16, 2] = t11
    dval[16, 3] = t10
    dval[16, 4] = meta*t39
    dval[17, 0] = t48
    dval[17, 1] = t48
    dval[17, 3] = 2*t11
    dval[17, 4] = t0*t15
    dval[18, 0] = t50
    dval[18, 1] = t50
    dval[18, 2] = t51
    dval[18, 3] = t13
    dval[18, 4] = t12*t42
    dval[19, 0] = t53
    dval[19, 1] = t53
    dval[19, 2] = t16
    dval[19, 3] = t51
    dval[19, 4] = t15*t39
    dval[20, 0] = w
    dval[20, 4] = xi
    dval[21, 0] = t37
    dval[21, 2] = t6
    dval[21, 4] = t54
    dval[22, 0] = t40
    dval[22, 3] = t6
    dval[22, 4] = t55
    dval[23, 0] = t43
    dval[23, 2] = 2*t17
    dval[23, 4] = t12*xi
    dval[24, 0] = t45
    dval[24, 2] = t18
    dval[24, 3] = t17
    dval[24, 4] = meta*t54
    dval[25, 0] = t47
    dval[25, 3] = 2*t18
    dval[25, 4] = t15*xi
    dval[26, 0] = t49
    dval[26, 2] = t56
    dval[26, 3] = t19
    dval[26, 4] = t12*t55
    dval[27, 0] = t52
    dval[27, 2] = t21
    dval[27, 3] = t56
    dval[27, 4] = t15*t54
    dval[28, 1] = w
    dval[28, 4] = eta
    dval[29, 1] = t37
    dval[29, 2] = t9
    dval[29, 4] = t57
    dval[30, 1] = t40
    dval[30, 3] = t9
    dval[30, 4] = t58
    dval[31, 1] = t43
    dval[31, 2] = 2*t22
    dval[31, 4] = eta*t12
    dval[32, 1] = t45
    dval[32, 2] = t23
    dval[32, 3] = t22
    dval[32, 4] = meta*t57
    dval[33, 1] = t47
    dval[33, 3] = 2*t23
    dval[33, 4] = eta*t15
    dval[34, 1] = t49
    dval[34, 2] = t59
    dval[34, 3] = t24
    dval[34, 4] = t12*t58
    dval[35, 1] = t52
    dval[35, 2] = t26
    dval[35, 3] = t59
    dval[35, 4] = t15*t57


@numba.njit(cache=True)
def point_power_moments_quad4_tri3(q, val, dval):
    """Increments of Me (ks x ks), De (ks), R (ks x 6) at one point of a quad4 slave / tri3 master pair, w N_i N_k, w N_i, w N_i P_p, and their derivatives w.r.t. (xi_s, eta_s, xi_m, eta_m, w)."""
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
    t37 = mxi*t31
    t38 = meta*t31
    t39 = mxi**2
    t40 = meta**2
    t41 = mxi*t32
    t42 = meta*t32
    t43 = mxi*t34
    t44 = meta*t34
    t45 = mxi*t36
    t46 = meta*t36
    t47 = 2*xi
    t48 = t47 - 2
    t49 = 2*eta
    t50 = t49 - 2
    t51 = t0*t6 - t7
    t52 = t13*t50
    t53 = t11*t3
    t54 = t10*t12
    t55 = t0*t54 - t5*t54
    t56 = t13*t2 - t13*t9
    t57 = (1/16)*t10*t11
    t58 = t48*t54
    t59 = t16*t2 - t17
    t60 = t10*t15
    t61 = t47 + 2
    t62 = t54*t61
    t63 = t2*t22 - t22*t9
    t64 = t10*t21
    t65 = t49 + 2
    t66 = t0*t26 - t26*t5
    t67 = t13*t65
    t68 = t11*t24
    t69 = -t30
    t70 = -t35
    t71 = (1/4)*t2
    t72 = t0*t71
    t73 = -t33
    t74 = t5*t71
    t75 = t29*t9
    t76 = (1/4)*t9
    t77 = t5*t76
    t78 = -t75
    t79 = t0*t76
    t80 = mxi*t30
    t81 = mxi*t35
    t82 = mxi*t72
    t83 = meta*t30
    t84 = meta*t35
    t85 = t30*t39
    t86 = t35*t39
    t87 = (1/2)*w
    t88 = t2*t87
    t89 = t0*t88
    t90 = meta*t80
    t91 = meta*t81
    t92 = t30*t40
    t93 = t35*t40
    t94 = mxi*t33
    t95 = mxi*t74
    t96 = meta*t33
    t97 = t33*t39
    t98 = t5*t88
    t99 = meta*t94
    t100 = t33*t40
    t101 = mxi*t75
    t102 = mxi*t77
    t103 = meta*t75
    t104 = t39*t75
    t105 = t87*t9
    t106 = t105*t5
    t107 = meta*t101
    t108 = t40*t75
    t109 = mxi*t79
    t110 = t0*t105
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
    dval[20, 2] = 0.0
    dval[20, 3] = 0.0
    dval[21, 3] = 0.0
    dval[22, 2] = 0.0
    dval[23, 3] = 0.0
    dval[25, 2] = 0.0
    dval[26, 2] = 0.0
    dval[26, 3] = 0.0
    dval[27, 3] = 0.0
    dval[28, 2] = 0.0
    dval[29, 3] = 0.0
    dval[31, 2] = 0.0
    dval[32, 2] = 0.0
    dval[32, 3] = 0.0
    dval[33, 3] = 0.0
    dval[34, 2] = 0.0
    dval[35, 3] = 0.0
    dval[37, 2] = 0.0
    dval[38, 2] = 0.0
    dval[38, 3] = 0.0
    dval[39, 3] = 0.0
    dval[40, 2] = 0.0
    dval[41, 3] = 0.0
    dval[43, 2] = 0.0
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
    val[20] = t31
    val[21] = t37
    val[22] = t38
    val[23] = t31*t39
    val[24] = meta*t37
    val[25] = t31*t40
    val[26] = t32
    val[27] = t41
    val[28] = t42
    val[29] = t32*t39
    val[30] = meta*t41
    val[31] = t32*t40
    val[32] = t34
    val[33] = t43
    val[34] = t44
    val[35] = t34*t39
    val[36] = meta*t43
    val[37] = t34*t40
    val[38] = t36
    val[39] = t45
    val[40] = t46
    val[41] = t36*t39
    val[42] = meta*t45
    val[43] = t36*t40
    dval[0, 0] = t48*t6
    dval[0, 1] = t16*t50
    dval[0, 4] = t4
    dval[1, 0] = t51
    dval[1, 1] = t52
    dval[1, 4] = t53
    dval[2, 0] = t55
    dval[2, 1] = t56
    dval[2, 4] = t57
    dval[3, 0] = t58
    dval[3, 1] = t59
    dval[3, 4] = t60
    dval[4, 0] = t51
    dval[4, 1] = t52
    dval[4, 4] = t53
    dval[5, 0] = t6*t61
    dval[5, 1] = t22*t50
    dval[5, 4] = t20
    dval[6, 0] = t62
    dval[6, 1] = t63
    dval[6, 4] = t64
    dval[7, 0] = t55
    dval[7, 1] = t56
    dval[7, 4] = t57
    dval[8, 0] = t55
    dval[8, 1] = t56
    dval[8, 4] = t57
    dval[9, 0] = t62
    dval[9, 1] = t63
    dval[9, 4] = t64
    dval[10, 0] = t26*t61
    dval[10, 1] = t22*t65
    dval[10, 4] = t25
    dval[11, 0] = t66
    dval[11, 1] = t67
    dval[11, 4] = t68
    dval[12, 0] = t58
    dval[12, 1] = t59
    dval[12, 4] = t60
    dval[13, 0] = t55
    dval[13, 1] = t56
    dval[13, 4] = t57
    dval[14, 0] = t66
    dval[14, 1] = t67
    dval[14, 4] = t68
    dval[15, 0] = t26*t48
    dval[15, 1] = t16*t65
    dval[15, 4] = t28
    dval[16, 0] = t69
    dval[16, 1] = t70
    dval[16, 4] = t72
    dval[17, 0] = t30
    dval[17, 1] = t73
    dval[17, 4] = t74
    dval[18, 0] = t75
    dval[18, 1] = t33
    dval[18, 4] = t77
    dval[19, 0] = t78
    dval[19, 1] = t35
    dval[19, 4] = t79
    dval[20, 0] = t69
    dval[20, 1] = t70
    dval[20, 4] = t72
    dval[21, 0] = -t80
    dval[21, 1] = -t81
    dval[21, 2] = t31
    dval[21, 4] = t82
    dval[22, 0] = -t83
    dval[22, 1] = -t84
    dval[22, 3] = t31
    dval[22, 4] = meta*t72
    dval[23, 0] = -t85
    dval[23, 1] = -t86
    dval[23, 2] = mxi*t89
    dval[23, 4] = t39*t72
    dval[24, 0] = -t90
    dval[24, 1] = -t91
    dval[24, 2] = t38
    dval[24, 3] = t37
    dval[24, 4] = meta*t82
    dval[25, 0] = -t92
    dval[25, 1] = -t93
    dval[25, 3] = meta*t89
    dval[25, 4] = t40*t72
    dval[26, 0] = t30
    dval[26, 1] = t73
    dval[26, 4] = t74
    dval[27, 0] = t80
    dval[27, 1] = -t94
    dval[27, 2] = t32
    dval[27, 4] = t95
    dval[28, 0] = t83
    dval[28, 1] = -t96
    dval[28, 3] = t32
    dval[28, 4] = meta*t74
    dval[29, 0] = t85
    dval[29, 1] = -t97
    dval[29, 2] = mxi*t98
    dval[29, 4] = t39*t74
    dval[30, 0] = t90
    dval[30, 1] = -t99
    dval[30, 2] = t42
    dval[30, 3] = t41
    dval[30, 4] = meta*t95
    dval[31, 0] = t92
    dval[31, 1] = -t100
    dval[31, 3] = meta*t98
    dval[31, 4] = t40*t74
    dval[32, 0] = t75
    dval[32, 1] = t33
    dval[32, 4] = t77
    dval[33, 0] = t101
    dval[33, 1] = t94
    dval[33, 2] = t34
    dval[33, 4] = t102
    dval[34, 0] = t103
    dval[34, 1] = t96
    dval[34, 3] = t34
    dval[34, 4] = meta*t77
    dval[35, 0] = t104
    dval[35, 1] = t97
    dval[35, 2] = mxi*t106
    dval[35, 4] = t39*t77
    dval[36, 0] = t107
    dval[36, 1] = t99
    dval[36, 2] = t44
    dval[36, 3] = t43
    dval[36, 4] = meta*t102
    dval[37, 0] = t108
    dval[37, 1] = t100
    dval[37, 3] = meta*t106
    dval[37, 4] = t40*t77
    dval[38, 0] = t78
    dval[38, 1] = t35
    dval[38, 4] = t79
    dval[39, 0] = -t101
    dval[39, 1] = t81
    dval[39, 2] = t36
    dval[39, 4] = t109
    dval[40, 0] = -t103
    dval[40, 1] = t84
    dval[40, 3] = t36
    dval[40, 4] = meta*t79
    dval[41, 0] = -t104
    dval[41, 1] = t86
    dval[41, 2] = mxi*t110
    dval[41, 4] = t39*t79
    dval[42, 0] = -t107
    dval[42, 1] = t91
    dval[42, 2] = t46
    dval[42, 3] = t45
    dval[42, 4] = meta*t109
    dval[43, 0] = -t108
    dval[43, 1] = t93
    dval[43, 3] = meta*t110
    dval[43, 4] = t40*t79


@numba.njit(cache=True)
def point_power_moments_quad4_quad4(q, val, dval):
    """Increments of Me (ks x ks), De (ks), R (ks x 8) at one point of a quad4 slave / quad4 master pair, w N_i N_k, w N_i, w N_i P_p, and their derivatives w.r.t. (xi_s, eta_s, xi_m, eta_m, w)."""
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
    t37 = mxi*t31
    t38 = meta*t31
    t39 = mxi**2
    t40 = t31*t39
    t41 = meta**2
    t42 = t31*t41
    t43 = mxi*t32
    t44 = meta*t32
    t45 = t32*t39
    t46 = t32*t41
    t47 = mxi*t34
    t48 = meta*t34
    t49 = t34*t39
    t50 = t34*t41
    t51 = mxi*t36
    t52 = meta*t36
    t53 = t36*t39
    t54 = t36*t41
    t55 = 2*xi
    t56 = t55 - 2
    t57 = 2*eta
    t58 = t57 - 2
    t59 = t0*t6 - t7
    t60 = t13*t58
    t61 = t11*t3
    t62 = t10*t12
    t63 = t0*t62 - t5*t62
    t64 = t13*t2 - t13*t9
    t65 = (1/16)*t10*t11
    t66 = t56*t62
    t67 = t16*t2 - t17
    t68 = t10*t15
    t69 = t55 + 2
    t70 = t62*t69
    t71 = t2*t22 - t22*t9
    t72 = t10*t21
    t73 = t57 + 2
    t74 = t0*t26 - t26*t5
    t75 = t13*t73
    t76 = t11*t24
    t77 = -t30
    t78 = -t35
    t79 = (1/4)*t2
    t80 = t0*t79
    t81 = -t33
    t82 = t5*t79
    t83 = t29*t9
    t84 = (1/4)*t9
    t85 = t5*t84
    t86 = -t83
    t87 = t0*t84
    t88 = mxi*t30
    t89 = mxi*t35
    t90 = mxi*t80
    t91 = meta*t30
    t92 = meta*t35
    t93 = meta*t80
    t94 = t30*t39
    t95 = t35*t39
    t96 = (1/2)*w
    t97 = t2*t96
    t98 = t0*t97
    t99 = mxi*t98
    t100 = meta*t88
    t101 = meta*t89
    t102 = t30*t41
    t103 = t35*t41
    t104 = t39*t91
    t105 = t39*t92
    t106 = meta*t99
    t107 = t41*t88
    t108 = t41*t89
    t109 = mxi*t33
    t110 = mxi*t82
    t111 = meta*t33
    t112 = meta*t82
    t113 = t33*t39
    t114 = t5*t97
    t115 = mxi*t114
    t116 = meta*t109
    t117 = t33*t41
    t118 = t111*t39
    t119 = meta*t115
    t120 = t109*t41
    t121 = mxi*t83
    t122 = mxi*t85
    t123 = meta*t83
    t124 = meta*t85
    t125 = t39*t83
    t126 = t9*t96
    t127 = t126*t5
    t128 = mxi*t127
    t129 = meta*t121
    t130 = t41*t83
    t131 = t123*t39
    t132 = meta*t128
    t133 = t121*t41
    t134 = mxi*t87
    t135 = meta*t87
    t136 = t0*t126
    t137 = mxi*t136
    t138 = meta*t137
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
    dval[20, 2] = 0.0
    dval[20, 3] = 0.0
    dval[21, 3] = 0.0
    dval[22, 2] = 0.0
    dval[23, 3] = 0.0
    dval[25, 2] = 0.0
    dval[28, 2] = 0.0
    dval[28, 3] = 0.0
    dval[29, 3] = 0.0
    dval[30, 2] = 0.0
    dval[31, 3] = 0.0
    dval[33, 2] = 0.0
    dval[36, 2] = 0.0
    dval[36, 3] = 0.0
    dval[37, 3] = 0.0
    dval[38, 2] = 0.0
    dval[39, 3] = 0.0
    dval[41, 2] = 0.0
    dval[44, 2] = 0.0
    dval[44, 3] = 0.0
    dval[45, 3] = 0.0
    dval[46, 2] = 0.0
    dval[47, 3] = 0.0
    dval[49, 2] = 0.0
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
    val[20] = t31
    val[21] = t37
    val[22] = t38
    val[23] = t40
    val[24] = meta*t37
    val[25] = t42
    val[26] = t38*t39
    val[27] = t37*t41
    val[28] = t32
    val[29] = t43
    val[30] = t44
    val[31] = t45
    val[32] = meta*t43
    val[33] = t46
    val[34] = t39*t44
    val[35] = t41*t43
    val[36] = t34
    val[37] = t47
    val[38] = t48
    val[39] = t49
    val[40] = meta*t47
    val[41] = t50
    val[42] = t39*t48
    val[43] = t41*t47
    val[44] = t36
    val[45] = t51
    val[46] = t52
    val[47] = t53
    val[48] = meta*t51
    val[49] = t54
    val[50] = t39*t52
    val[51] = t41*t51
    dval[0, 0] = t56*t6
    dval[0, 1] = t16*t58
    dval[0, 4] = t4
    dval[1, 0] = t59
    dval[1, 1] = t60
    dval[1, 4] = t61
    dval[2, 0] = t63
    dval[2, 1] = t64
    dval[2, 4] = t65
    dval[3, 0] = t66
    dval[3, 1] = t67
    dval[3, 4] = t68
    dval[4, 0] = t59
    dval[4, 1] = t60
    dval[4, 4] = t61
    dval[5, 0] = t6*t69
    dval[5, 1] = t22*t58
    dval[5, 4] = t20
    dval[6, 0] = t70
    dval[6, 1] = t71
    dval[6, 4] = t72
    dval[7, 0] = t63
    dval[7, 1] = t64
    dval[7, 4] = t65
    dval[8, 0] = t63
    dval[8, 1] = t64
    dval[8, 4] = t65
    dval[9, 0] = t70
    dval[9, 1] = t71
    dval[9, 4] = t72
    dval[10, 0] = t26*t69
    dval[10, 1] = t22*t73
    dval[10, 4] = t25
    dval[11, 0] = t74
    dval[11, 1] = t75
    dval[11, 4] = t76
    dval[12, 0] = t66
    dval[12, 1] = t67
    dval[12, 4] = t68
    dval[13, 0] = t63
    dval[13, 1] = t64
    dval[13, 4] = t65
    dval[14, 0] = t74
    dval[14, 1] = t75
    dval[14, 4] = t76
    dval[15, 0] = t26*t56
    dval[15, 1] = t16*t73
    dval[15, 4] = t28
    dval[16, 0] = t77
    dval[16, 1] = t78
    dval[16, 4] = t80
    dval[17, 0] = t30
    dval[17, 1] = t81
    dval[17, 4] = t82
    dval[18, 0] = t83
    dval[18, 1] = t33
    dval[18, 4] = t85
    dval[19, 0] = t86
    dval[19, 1] = t35
    dval[19, 4] = t87
    dval[20, 0] = t77
    dval[20, 1] = t78
    dval[20, 4] = t80
    dval[21, 0] = -t88
    dval[21, 1] = -t89
    dval[21, 2] = t31
    dval[21, 4] = t90
    dval[22, 0] = -t91
    dval[22, 1] = -t92
    dval[22, 3] = t31
    dval[22, 4] = t93
    dval[23, 0] = -t94
    dval[23, 1] = -t95
    dval[23, 2] = t99
    dval[23, 4] = t39*t80
    dval[24, 0] = -t100
    dval[24, 1] = -t101
    dval[24, 2] = t38
    dval[24, 3] = t37
    dval[24, 4] = meta*t90
    dval[25, 0] = -t102
    dval[25, 1] = -t103
    dval[25, 3] = meta*t98
    dval[25, 4] = t41*t80
    dval[26, 0] = -t104
    dval[26, 1] = -t105
    dval[26, 2] = t106
    dval[26, 3] = t40
    dval[26, 4] = t39*t93
    dval[27, 0] = -t107
    dval[27, 1] = -t108
    dval[27, 2] = t42
    dval[27, 3] = t106
    dval[27, 4] = t41*t90
    dval[28, 0] = t30
    dval[28, 1] = t81
    dval[28, 4] = t82
    dval[29, 0] = t88
    dval[29, 1] = -t109
    dval[29, 2] = t32
    dval[29, 4] = t110
    dval[30, 0] = t91
    dval[30, 1] = -t111
    dval[30, 3] = t32
    dval[30, 4] = t112
    dval[31, 0] = t94
    dval[31, 1] = -t113
    dval[31, 2] = t115
    dval[31, 4] = t39*t82
    dval[32, 0] = t100
    dval[32, 1] = -t116
    dval[32, 2] = t44
    dval[32, 3] = t43
    dval[32, 4] = meta*t110
    dval[33, 0] = t102
    dval[33, 1] = -t117
    dval[33, 3] = meta*t114
    dval[33, 4] = t41*t82
    dval[34, 0] = t104
    dval[34, 1] = -t118
    dval[34, 2] = t119
    dval[34, 3] = t45
    dval[34, 4] = t112*t39
    dval[35, 0] = t107
    dval[35, 1] = -t120
    dval[35, 2] = t46
    dval[35, 3] = t119
    dval[35, 4] = t110*t41
    dval[36, 0] = t83
    dval[36, 1] = t33
    dval[36, 4] = t85
    dval[37, 0] = t121
    dval[37, 1] = t109
    dval[37, 2] = t34
    dval[37, 4] = t122
    dval[38, 0] = t123
    dval[38, 1] = t111
    dval[38, 3] = t34
    dval[38, 4] = t124
    dval[39, 0] = t125
    dval[39, 1] = t113
    dval[39, 2] = t128
    dval[39, 4] = t39*t85
    dval[40, 0] = t129
    dval[40, 1] = t116
    dval[40, 2] = t48
    dval[40, 3] = t47
    dval[40, 4] = meta*t122
    dval[41, 0] = t130
    dval[41, 1] = t117
    dval[41, 3] = meta*t127
    dval[41, 4] = t41*t85
    dval[42, 0] = t131
    dval[42, 1] = t118
    dval[42, 2] = t132
    dval[42, 3] = t49
    dval[42, 4] = t124*t39
    dval[43, 0] = t133
    dval[43, 1] = t120
    dval[43, 2] = t50
    dval[43, 3] = t132
    dval[43, 4] = t122*t41
    dval[44, 0] = t86
    dval[44, 1] = t35
    dval[44, 4] = t87
    dval[45, 0] = -t121
    dval[45, 1] = t89
    dval[45, 2] = t36
    dval[45, 4] = t134
    dval[46, 0] = -t123
    dval[46, 1] = t92
    dval[46, 3] = t36
    dval[46, 4] = t135
    dval[47, 0] = -t125
    dval[47, 1] = t95
    dval[47, 2] = t137
    dval[47, 4] = t39*t87
    dval[48, 0] = -t129
    dval[48, 1] = t101
    dval[48, 2] = t52
    dval[48, 3] = t51
    dval[48, 4] = meta*t134
    dval[49, 0] = -t130
    dval[49, 1] = t103
    dval[49, 3] = meta*t136
    dval[49, 4] = t41*t87
    dval[50, 0] = -t131
    dval[50, 1] = t105
    dval[50, 2] = t138
    dval[50, 3] = t53
    dval[50, 4] = t135*t39
    dval[51, 0] = -t133
    dval[51, 1] = t108
    dval[51, 2] = t54
    dval[51, 3] = t138
    dval[51, 4] = t134*t41


@numba.njit(cache=True)
def point_power_moments_tri3_tri3_val(q, val):
    """Increments of Me (ks x ks), De (ks), R (ks x 6) at one point of a tri3 slave / tri3 master pair, w N_i N_k, w N_i, w N_i P_p, and their derivatives w.r.t. (xi_s, eta_s, xi_m, eta_m, w). Values only: the derivative output is left out."""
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
    t7 = mxi*t1
    t8 = mxi**2
    t9 = meta**2
    t10 = mxi*t4
    t11 = mxi*t6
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
    val[12] = t1
    val[13] = t7
    val[14] = meta*t1
    val[15] = t1*t8
    val[16] = meta*t7
    val[17] = t1*t9
    val[18] = t4
    val[19] = t10
    val[20] = meta*t4
    val[21] = t4*t8
    val[22] = meta*t10
    val[23] = t4*t9
    val[24] = t6
    val[25] = t11
    val[26] = meta*t6
    val[27] = t6*t8
    val[28] = meta*t11
    val[29] = t6*t9


@numba.njit(cache=True)
def point_power_moments_tri3_quad4_val(q, val):
    """Increments of Me (ks x ks), De (ks), R (ks x 8) at one point of a tri3 slave / quad4 master pair, w N_i N_k, w N_i, w N_i P_p, and their derivatives w.r.t. (xi_s, eta_s, xi_m, eta_m, w). Values only: the derivative output is left out."""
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
    t7 = mxi*t1
    t8 = meta*t1
    t9 = mxi**2
    t10 = meta**2
    t11 = mxi*t4
    t12 = meta*t4
    t13 = mxi*t6
    t14 = meta*t6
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
    val[12] = t1
    val[13] = t7
    val[14] = t8
    val[15] = t1*t9
    val[16] = meta*t7
    val[17] = t1*t10
    val[18] = t8*t9
    val[19] = t10*t7
    val[20] = t4
    val[21] = t11
    val[22] = t12
    val[23] = t4*t9
    val[24] = meta*t11
    val[25] = t10*t4
    val[26] = t12*t9
    val[27] = t10*t11
    val[28] = t6
    val[29] = t13
    val[30] = t14
    val[31] = t6*t9
    val[32] = meta*t13
    val[33] = t10*t6
    val[34] = t14*t9
    val[35] = t10*t13


@numba.njit(cache=True)
def point_power_moments_quad4_tri3_val(q, val):
    """Increments of Me (ks x ks), De (ks), R (ks x 6) at one point of a quad4 slave / tri3 master pair, w N_i N_k, w N_i, w N_i P_p, and their derivatives w.r.t. (xi_s, eta_s, xi_m, eta_m, w). Values only: the derivative output is left out."""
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
    t24 = mxi*t19
    t25 = mxi**2
    t26 = meta**2
    t27 = mxi*t21
    t28 = mxi*t22
    t29 = mxi*t23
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
    val[20] = t19
    val[21] = t24
    val[22] = meta*t19
    val[23] = t19*t25
    val[24] = meta*t24
    val[25] = t19*t26
    val[26] = t21
    val[27] = t27
    val[28] = meta*t21
    val[29] = t21*t25
    val[30] = meta*t27
    val[31] = t21*t26
    val[32] = t22
    val[33] = t28
    val[34] = meta*t22
    val[35] = t22*t25
    val[36] = meta*t28
    val[37] = t22*t26
    val[38] = t23
    val[39] = t29
    val[40] = meta*t23
    val[41] = t23*t25
    val[42] = meta*t29
    val[43] = t23*t26


@numba.njit(cache=True)
def point_power_moments_quad4_quad4_val(q, val):
    """Increments of Me (ks x ks), De (ks), R (ks x 8) at one point of a quad4 slave / quad4 master pair, w N_i N_k, w N_i, w N_i P_p, and their derivatives w.r.t. (xi_s, eta_s, xi_m, eta_m, w). Values only: the derivative output is left out."""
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
    t24 = mxi*t19
    t25 = meta*t19
    t26 = mxi**2
    t27 = meta**2
    t28 = mxi*t21
    t29 = meta*t21
    t30 = mxi*t22
    t31 = meta*t22
    t32 = mxi*t23
    t33 = meta*t23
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
    val[20] = t19
    val[21] = t24
    val[22] = t25
    val[23] = t19*t26
    val[24] = meta*t24
    val[25] = t19*t27
    val[26] = t25*t26
    val[27] = t24*t27
    val[28] = t21
    val[29] = t28
    val[30] = t29
    val[31] = t21*t26
    val[32] = meta*t28
    val[33] = t21*t27
    val[34] = t26*t29
    val[35] = t27*t28
    val[36] = t22
    val[37] = t30
    val[38] = t31
    val[39] = t22*t26
    val[40] = meta*t30
    val[41] = t22*t27
    val[42] = t26*t31
    val[43] = t27*t30
    val[44] = t23
    val[45] = t32
    val[46] = t33
    val[47] = t23*t26
    val[48] = meta*t32
    val[49] = t23*t27
    val[50] = t26*t33
    val[51] = t27*t32


@numba.njit(cache=True, nogil=True)
def pair_power_moments_tri3_tri3(xs, xm, nvert, kind, va, vb, gp, gw, need, val, jac):
    """Moments Me, De and the power moments R of the tri3 slave / tri3 master pairs with need[i] (val: (n, nv)) and their derivatives w.r.t. the 3 (ks + km) facet coordinates (jac: (n, nv, nc)); other rows untouched."""
    ks = 3
    km = 3
    nc = 3 * (ks + km)
    nv = ks * ks + ks + ks * 6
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
                    point_power_moments_tri3_tri3(q, pv, dpv)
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
                point_power_moments_tri3_tri3(q, pv, dpv)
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
def pair_power_values_tri3_tri3(xs, xm, nvert, kind, va, vb, gp, gw, skip, val):
    """Moments Me, De, R of the tri3 slave / tri3 master pairs with skip[i] False (val: (n, nv); other rows untouched), without derivatives."""
    ks = 3
    km = 3
    nv = ks * ks + ks + ks * 6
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
                point_power_moments_tri3_tri3_val(q, pv)
                for r in range(nv):
                    val[i, r] += pv[r]



@numba.njit(cache=True, nogil=True)
def pair_power_moments_tri3_quad4(xs, xm, nvert, kind, va, vb, gp, gw, need, val, jac):
    """Moments Me, De and the power moments R of the tri3 slave / quad4 master pairs with need[i] (val: (n, nv)) and their derivatives w.r.t. the 3 (ks + km) facet coordinates (jac: (n, nv, nc)); other rows untouched."""
    ks = 3
    km = 4
    nc = 3 * (ks + km)
    nv = ks * ks + ks + ks * 8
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
                    point_power_moments_tri3_quad4(q, pv, dpv)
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
                point_power_moments_tri3_quad4(q, pv, dpv)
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
def pair_power_values_tri3_quad4(xs, xm, nvert, kind, va, vb, gp, gw, skip, val):
    """Moments Me, De, R of the tri3 slave / quad4 master pairs with skip[i] False (val: (n, nv); other rows untouched), without derivatives."""
    ks = 3
    km = 4
    nv = ks * ks + ks + ks * 8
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
                point_power_moments_tri3_quad4_val(q, pv)
                for r in range(nv):
                    val[i, r] += pv[r]



@numba.njit(cache=True, nogil=True)
def pair_power_moments_quad4_tri3(xs, xm, nvert, kind, va, vb, gp, gw, need, val, jac):
    """Moments Me, De and the power moments R of the quad4 slave / tri3 master pairs with need[i] (val: (n, nv)) and their derivatives w.r.t. the 3 (ks + km) facet coordinates (jac: (n, nv, nc)); other rows untouched."""
    ks = 4
    km = 3
    nc = 3 * (ks + km)
    nv = ks * ks + ks + ks * 6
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
                    point_power_moments_quad4_tri3(q, pv, dpv)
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
                point_power_moments_quad4_tri3(q, pv, dpv)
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
def pair_power_values_quad4_tri3(xs, xm, nvert, kind, va, vb, gp, gw, skip, val):
    """Moments Me, De, R of the quad4 slave / tri3 master pairs with skip[i] False (val: (n, nv); other rows untouched), without derivatives."""
    ks = 4
    km = 3
    nv = ks * ks + ks + ks * 6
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
                point_power_moments_quad4_tri3_val(q, pv)
                for r in range(nv):
                    val[i, r] += pv[r]



@numba.njit(cache=True, nogil=True)
def pair_power_moments_quad4_quad4(xs, xm, nvert, kind, va, vb, gp, gw, need, val, jac):
    """Moments Me, De and the power moments R of the quad4 slave / quad4 master pairs with need[i] (val: (n, nv)) and their derivatives w.r.t. the 3 (ks + km) facet coordinates (jac: (n, nv, nc)); other rows untouched."""
    ks = 4
    km = 4
    nc = 3 * (ks + km)
    nv = ks * ks + ks + ks * 8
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
                    point_power_moments_quad4_quad4(q, pv, dpv)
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
                point_power_moments_quad4_quad4(q, pv, dpv)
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
def pair_power_values_quad4_quad4(xs, xm, nvert, kind, va, vb, gp, gw, skip, val):
    """Moments Me, De, R of the quad4 slave / quad4 master pairs with skip[i] False (val: (n, nv); other rows untouched), without derivatives."""
    ks = 4
    km = 4
    nv = ks * ks + ks + ks * 8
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
                point_power_moments_quad4_quad4_val(q, pv)
                for r in range(nv):
                    val[i, r] += pv[r]

