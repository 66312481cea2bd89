"""Generated numba kernels: DO NOT EDIT.

Generator: codegen/generate_mortar_quadratic3.py
Command: python -m codegen.generate_mortar_quadratic3
sympy: 1.14.0
Generator source hash: ebc3d6c32409bd6c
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
)

@numba.njit(cache=True)
def point_moments_tri6_tri6_pieces(q, pmap, val, dval):
    """Increments of Me (6 x 6), De (6), Q (6 x 6) of a tri6 slave / tri6 master at one point of a piece pair, w N_i N_k, w N_i, w N_i Nm_l with the parent coordinates c + A xi of both pieces (pmap: cs, As row-major, cm, Am), and their derivatives w.r.t. (xi_s, eta_s, xi_m, eta_m, w)."""
    xi = q[0]
    eta = q[1]
    mxi = q[2]
    meta = q[3]
    w = q[4]
    cs0 = pmap[0]
    cs1 = pmap[1]
    As0 = pmap[2]
    As1 = pmap[3]
    As2 = pmap[4]
    As3 = pmap[5]
    cm0 = pmap[6]
    cm1 = pmap[7]
    Am0 = pmap[8]
    Am1 = pmap[9]
    Am2 = pmap[10]
    Am3 = pmap[11]
    t0 = As0*xi
    t1 = As1*eta
    t2 = 2*cs0 + 2*t0 + 2*t1 - 1
    t3 = As2*xi
    t4 = As3*eta
    t5 = 2*cs1 + 2*t3 + 2*t4
    t6 = -t2 - t5
    t7 = t6**2
    t8 = cs0 + t0 + t1
    t9 = cs1 + t3 + t4
    t10 = -t8 - t9 + 1
    t11 = t10**2
    t12 = t11*t7
    t13 = t2*t8
    t14 = t10*t6
    t15 = t14*w
    t16 = t13*t15
    t17 = t5 - 1
    t18 = t17*t9
    t19 = t15*t18
    t20 = 4*cs0 + 4*t0 + 4*t1
    t21 = 4*cs1 + 4*t3 + 4*t4
    t22 = -t20 - t21 + 4
    t23 = t22*t8
    t24 = t15*t23
    t25 = t20*t9
    t26 = t15*t25
    t27 = t11*t6
    t28 = t21*t27
    t29 = t28*w
    t30 = t8**2
    t31 = t2**2
    t32 = t30*t31
    t33 = t13*w
    t34 = t18*t33
    t35 = t2*t30
    t36 = t22*t35
    t37 = t36*w
    t38 = t25*t33
    t39 = t10*t21
    t40 = t33*t39
    t41 = t9**2
    t42 = t17**2
    t43 = t41*t42
    t44 = t18*w
    t45 = t23*t44
    t46 = t17*t41
    t47 = t20*t46
    t48 = t47*w
    t49 = t39*t44
    t50 = t22**2
    t51 = t30*t50
    t52 = t23*w
    t53 = t25*t52
    t54 = t39*t52
    t55 = t20**2
    t56 = t41*t55
    t57 = t25*w
    t58 = t39*t57
    t59 = t21**2
    t60 = t11*t59
    t61 = t39*w
    t62 = Am0*mxi
    t63 = Am1*meta
    t64 = 2*cm0 + 2*t62 + 2*t63 - 1
    t65 = Am2*mxi
    t66 = Am3*meta
    t67 = 2*cm1 + 2*t65 + 2*t66
    t68 = -t64 - t67
    t69 = cm0 + t62 + t63
    t70 = cm1 + t65 + t66
    t71 = -t69 - t70 + 1
    t72 = t15*t71
    t73 = t15*t69
    t74 = t67 - 1
    t75 = t15*t70
    t76 = 4*cm0 + 4*t62 + 4*t63
    t77 = 4*cm1 + 4*t65 + 4*t66
    t78 = -t76 - t77 + 4
    t79 = t33*t71
    t80 = t33*t69
    t81 = t33*t70
    t82 = t44*t71
    t83 = t44*t69
    t84 = t44*t70
    t85 = t52*t71
    t86 = t52*t69
    t87 = t52*t70
    t88 = t57*t71
    t89 = t57*t69
    t90 = t57*t70
    t91 = t61*t71
    t92 = t61*t69
    t93 = t61*t70
    t94 = 4*As0
    t95 = 4*As2
    t96 = -t94 - t95
    t97 = t27*w
    t98 = 2*As0
    t99 = 2*As2
    t100 = -t98 - t99
    t101 = t10*w
    t102 = t100*t101
    t103 = 4*As1
    t104 = 4*As3
    t105 = -t103 - t104
    t106 = 2*As1
    t107 = 2*As3
    t108 = -t106 - t107
    t109 = t101*t108
    t110 = t10*t33
    t111 = -As0 - As2
    t112 = t33*t6
    t113 = t15*t8
    t114 = t15*t2
    t115 = As0*t114 + t100*t110 + t111*t112 + t113*t98
    t116 = -As1 - As3
    t117 = As1*t114 + t106*t113 + t108*t110 + t112*t116
    t118 = t13*t14
    t119 = t10*t44
    t120 = t44*t6
    t121 = t15*t9
    t122 = t15*t17
    t123 = As2*t122 + t100*t119 + t111*t120 + t121*t99
    t124 = As3*t122 + t107*t121 + t108*t119 + t116*t120
    t125 = t14*t18
    t126 = t10*t52
    t127 = t52*t6
    t128 = t15*t22
    t129 = As0*t128 + t100*t126 + t111*t127 + t113*t96
    t130 = As1*t128 + t105*t113 + t108*t126 + t116*t127
    t131 = t14*t23
    t132 = t10*t57
    t133 = t57*t6
    t134 = t15*t20
    t135 = As2*t134 + t100*t132 + t111*t133 + t121*t94
    t136 = As3*t134 + t103*t121 + t108*t132 + t116*t133
    t137 = t14*t25
    t138 = t21*w
    t139 = t11*t138
    t140 = t15*t21
    t141 = t100*t139 + t100*t140 + t95*t97
    t142 = t104*t97 + t108*t139 + t108*t140
    t143 = t8*w
    t144 = t143*t98
    t145 = t35*w
    t146 = t106*t143
    t147 = t44*t8
    t148 = t33*t9
    t149 = t2*t44
    t150 = t17*t33
    t151 = As0*t149 + As2*t150 + t147*t98 + t148*t99
    t152 = As1*t149 + As3*t150 + t106*t147 + t107*t148
    t153 = t13*t18
    t154 = t22*w
    t155 = t154*t30
    t156 = t22*t33
    t157 = t145*t96 + t155*t98 + t156*t98
    t158 = t105*t145 + t106*t155 + t106*t156
    t159 = t57*t8
    t160 = t2*t57
    t161 = t20*t33
    t162 = As0*t160 + As2*t161 + t148*t94 + t159*t98
    t163 = As1*t160 + As3*t161 + t103*t148 + t106*t159
    t164 = t13*t25
    t165 = t21*t33
    t166 = t61*t8
    t167 = t2*t61
    t168 = As0*t167 + t110*t95 + t111*t165 + t166*t98
    t169 = As1*t167 + t104*t110 + t106*t166 + t116*t165
    t170 = t13*t39
    t171 = t9*w
    t172 = t171*t99
    t173 = t46*w
    t174 = t107*t171
    t175 = t52*t9
    t176 = t22*t44
    t177 = t17*t52
    t178 = As0*t176 + As2*t177 + t147*t96 + t175*t99
    t179 = As1*t176 + As3*t177 + t105*t147 + t107*t175
    t180 = t18*t23
    t181 = t20*w
    t182 = t181*t41
    t183 = t20*t44
    t184 = t173*t94 + t182*t99 + t183*t99
    t185 = t103*t173 + t107*t182 + t107*t183
    t186 = t21*t44
    t187 = t61*t9
    t188 = t17*t61
    t189 = As2*t188 + t111*t186 + t119*t95 + t187*t99
    t190 = As3*t188 + t104*t119 + t107*t187 + t116*t186
    t191 = t18*t39
    t192 = 8*As0
    t193 = 8*As2
    t194 = 8*As1
    t195 = 8*As3
    t196 = t22*t57
    t197 = t20*t52
    t198 = As0*t196 + As2*t197 + t159*t96 + t175*t94
    t199 = As1*t196 + As3*t197 + t103*t175 + t105*t159
    t200 = t23*t25
    t201 = t21*t52
    t202 = t22*t61
    t203 = As0*t202 + t111*t201 + t126*t95 + t166*t96
    t204 = As1*t202 + t104*t126 + t105*t166 + t116*t201
    t205 = t23*t39
    t206 = t21*t57
    t207 = t20*t61
    t208 = As2*t207 + t111*t206 + t132*t95 + t187*t94
    t209 = As3*t207 + t103*t187 + t104*t132 + t116*t206
    t210 = t25*t39
    t211 = t6*w
    t212 = t111*t211
    t213 = t116*t211
    t214 = t2*w
    t215 = As0*t214
    t216 = As1*t214
    t217 = t17*w
    t218 = As2*t217
    t219 = As3*t217
    t220 = t143*t96
    t221 = As0*t154
    t222 = t105*t143
    t223 = As1*t154
    t224 = t171*t94
    t225 = As2*t181
    t226 = t103*t171
    t227 = As3*t181
    t228 = t111*t138
    t229 = t101*t95
    t230 = t116*t138
    t231 = t101*t104
    t232 = t68*t71
    t233 = 2*Am0
    t234 = 2*Am2
    t235 = -t233 - t234
    t236 = -Am0 - Am2
    t237 = t15*t68
    t238 = 2*Am1
    t239 = 2*Am3
    t240 = -t238 - t239
    t241 = -Am1 - Am3
    t242 = t14*t71
    t243 = t64*t69
    t244 = t15*t64
    t245 = t14*t69
    t246 = t70*t74
    t247 = t15*t74
    t248 = t14*t70
    t249 = t69*t78
    t250 = 4*Am0
    t251 = 4*Am2
    t252 = -t250 - t251
    t253 = t15*t78
    t254 = 4*Am1
    t255 = 4*Am3
    t256 = -t254 - t255
    t257 = t70*t76
    t258 = t15*t76
    t259 = t71*t77
    t260 = t15*t77
    t261 = t33*t68
    t262 = t13*t71
    t263 = t33*t64
    t264 = t13*t69
    t265 = t33*t74
    t266 = t13*t70
    t267 = t33*t78
    t268 = t33*t76
    t269 = t33*t77
    t270 = t44*t68
    t271 = t18*t71
    t272 = t44*t64
    t273 = t18*t69
    t274 = t44*t74
    t275 = t18*t70
    t276 = t44*t78
    t277 = t44*t76
    t278 = t44*t77
    t279 = t52*t68
    t280 = t23*t71
    t281 = t52*t64
    t282 = t23*t69
    t283 = t52*t74
    t284 = t23*t70
    t285 = t52*t78
    t286 = t52*t76
    t287 = t52*t77
    t288 = t57*t68
    t289 = t25*t71
    t290 = t57*t64
    t291 = t25*t69
    t292 = t57*t74
    t293 = t25*t70
    t294 = t57*t78
    t295 = t57*t76
    t296 = t57*t77
    t297 = t61*t68
    t298 = t39*t71
    t299 = t61*t64
    t300 = t39*t69
    t301 = t61*t74
    t302 = t39*t70
    t303 = t61*t78
    t304 = t61*t76
    t305 = t61*t77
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
    dval[21, 2] = 0.0
    dval[21, 3] = 0.0
    dval[22, 2] = 0.0
    dval[22, 3] = 0.0
    dval[23, 2] = 0.0
    dval[23, 3] = 0.0
    dval[24, 2] = 0.0
    dval[24, 3] = 0.0
    dval[25, 2] = 0.0
    dval[25, 3] = 0.0
    dval[26, 2] = 0.0
    dval[26, 3] = 0.0
    dval[27, 2] = 0.0
    dval[27, 3] = 0.0
    dval[28, 2] = 0.0
    dval[28, 3] = 0.0
    dval[29, 2] = 0.0
    dval[29, 3] = 0.0
    dval[30, 2] = 0.0
    dval[30, 3] = 0.0
    dval[31, 2] = 0.0
    dval[31, 3] = 0.0
    dval[32, 2] = 0.0
    dval[32, 3] = 0.0
    dval[33, 2] = 0.0
    dval[33, 3] = 0.0
    dval[34, 2] = 0.0
    dval[34, 3] = 0.0
    dval[35, 2] = 0.0
    dval[35, 3] = 0.0
    dval[36, 2] = 0.0
    dval[36, 3] = 0.0
    dval[37, 2] = 0.0
    dval[37, 3] = 0.0
    dval[38, 2] = 0.0
    dval[38, 3] = 0.0
    dval[39, 2] = 0.0
    dval[39, 3] = 0.0
    dval[40, 2] = 0.0
    dval[40, 3] = 0.0
    dval[41, 2] = 0.0
    dval[41, 3] = 0.0
    val[0] = t12*w
    val[1] = t16
    val[2] = t19
    val[3] = t24
    val[4] = t26
    val[5] = t29
    val[6] = t16
    val[7] = t32*w
    val[8] = t34
    val[9] = t37
    val[10] = t38
    val[11] = t40
    val[12] = t19
    val[13] = t34
    val[14] = t43*w
    val[15] = t45
    val[16] = t48
    val[17] = t49
    val[18] = t24
    val[19] = t37
    val[20] = t45
    val[21] = t51*w
    val[22] = t53
    val[23] = t54
    val[24] = t26
    val[25] = t38
    val[26] = t48
    val[27] = t53
    val[28] = t56*w
    val[29] = t58
    val[30] = t29
    val[31] = t40
    val[32] = t49
    val[33] = t54
    val[34] = t58
    val[35] = t60*w
    val[36] = t15
    val[37] = t33
    val[38] = t44
    val[39] = t52
    val[40] = t57
    val[41] = t61
    val[42] = t68*t72
    val[43] = t64*t73
    val[44] = t74*t75
    val[45] = t73*t78
    val[46] = t75*t76
    val[47] = t72*t77
    val[48] = t68*t79
    val[49] = t64*t80
    val[50] = t74*t81
    val[51] = t78*t80
    val[52] = t76*t81
    val[53] = t77*t79
    val[54] = t68*t82
    val[55] = t64*t83
    val[56] = t74*t84
    val[57] = t78*t83
    val[58] = t76*t84
    val[59] = t77*t82
    val[60] = t68*t85
    val[61] = t64*t86
    val[62] = t74*t87
    val[63] = t78*t86
    val[64] = t76*t87
    val[65] = t77*t85
    val[66] = t68*t88
    val[67] = t64*t89
    val[68] = t74*t90
    val[69] = t78*t89
    val[70] = t76*t90
    val[71] = t77*t88
    val[72] = t68*t91
    val[73] = t64*t92
    val[74] = t74*t93
    val[75] = t78*t92
    val[76] = t76*t93
    val[77] = t77*t91
    dval[0, 0] = t102*t7 + t96*t97
    dval[0, 1] = t105*t97 + t109*t7
    dval[0, 4] = t12
    dval[1, 0] = t115
    dval[1, 1] = t117
    dval[1, 4] = t118
    dval[2, 0] = t123
    dval[2, 1] = t124
    dval[2, 4] = t125
    dval[3, 0] = t129
    dval[3, 1] = t130
    dval[3, 4] = t131
    dval[4, 0] = t135
    dval[4, 1] = t136
    dval[4, 4] = t137
    dval[5, 0] = t141
    dval[5, 1] = t142
    dval[5, 4] = t28
    dval[6, 0] = t115
    dval[6, 1] = t117
    dval[6, 4] = t118
    dval[7, 0] = t144*t31 + t145*t94
    dval[7, 1] = t103*t145 + t146*t31
    dval[7, 4] = t32
    dval[8, 0] = t151
    dval[8, 1] = t152
    dval[8, 4] = t153
    dval[9, 0] = t157
    dval[9, 1] = t158
    dval[9, 4] = t36
    dval[10, 0] = t162
    dval[10, 1] = t163
    dval[10, 4] = t164
    dval[11, 0] = t168
    dval[11, 1] = t169
    dval[11, 4] = t170
    dval[12, 0] = t123
    dval[12, 1] = t124
    dval[12, 4] = t125
    dval[13, 0] = t151
    dval[13, 1] = t152
    dval[13, 4] = t153
    dval[14, 0] = t172*t42 + t173*t95
    dval[14, 1] = t104*t173 + t174*t42
    dval[14, 4] = t43
    dval[15, 0] = t178
    dval[15, 1] = t179
    dval[15, 4] = t180
    dval[16, 0] = t184
    dval[16, 1] = t185
    dval[16, 4] = t47
    dval[17, 0] = t189
    dval[17, 1] = t190
    dval[17, 4] = t191
    dval[18, 0] = t129
    dval[18, 1] = t130
    dval[18, 4] = t131
    dval[19, 0] = t157
    dval[19, 1] = t158
    dval[19, 4] = t36
    dval[20, 0] = t178
    dval[20, 1] = t179
    dval[20, 4] = t180
    dval[21, 0] = t144*t50 + t155*(-t192 - t193)
    dval[21, 1] = t146*t50 + t155*(-t194 - t195)
    dval[21, 4] = t51
    dval[22, 0] = t198
    dval[22, 1] = t199
    dval[22, 4] = t200
    dval[23, 0] = t203
    dval[23, 1] = t204
    dval[23, 4] = t205
    dval[24, 0] = t135
    dval[24, 1] = t136
    dval[24, 4] = t137
    dval[25, 0] = t162
    dval[25, 1] = t163
    dval[25, 4] = t164
    dval[26, 0] = t184
    dval[26, 1] = t185
    dval[26, 4] = t47
    dval[27, 0] = t198
    dval[27, 1] = t199
    dval[27, 4] = t200
    dval[28, 0] = t172*t55 + t182*t192
    dval[28, 1] = t174*t55 + t182*t194
    dval[28, 4] = t56
    dval[29, 0] = t208
    dval[29, 1] = t209
    dval[29, 4] = t210
    dval[30, 0] = t141
    dval[30, 1] = t142
    dval[30, 4] = t28
    dval[31, 0] = t168
    dval[31, 1] = t169
    dval[31, 4] = t170
    dval[32, 0] = t189
    dval[32, 1] = t190
    dval[32, 4] = t191
    dval[33, 0] = t203
    dval[33, 1] = t204
    dval[33, 4] = t205
    dval[34, 0] = t208
    dval[34, 1] = t209
    dval[34, 4] = t210
    dval[35, 0] = t102*t59 + t139*t193
    dval[35, 1] = t109*t59 + t139*t195
    dval[35, 4] = t60
    dval[36, 0] = t102 + t212
    dval[36, 1] = t109 + t213
    dval[36, 4] = t14
    dval[37, 0] = t144 + t215
    dval[37, 1] = t146 + t216
    dval[37, 4] = t13
    dval[38, 0] = t172 + t218
    dval[38, 1] = t174 + t219
    dval[38, 4] = t18
    dval[39, 0] = t220 + t221
    dval[39, 1] = t222 + t223
    dval[39, 4] = t23
    dval[40, 0] = t224 + t225
    dval[40, 1] = t226 + t227
    dval[40, 4] = t25
    dval[41, 0] = t228 + t229
    dval[41, 1] = t230 + t231
    dval[41, 4] = t39
    dval[42, 0] = t102*t232 + t212*t232
    dval[42, 1] = t109*t232 + t213*t232
    dval[42, 2] = t235*t72 + t236*t237
    dval[42, 3] = t237*t241 + t240*t72
    dval[42, 4] = t242*t68
    dval[43, 0] = t102*t243 + t212*t243
    dval[43, 1] = t109*t243 + t213*t243
    dval[43, 2] = Am0*t244 + t233*t73
    dval[43, 3] = Am1*t244 + t238*t73
    dval[43, 4] = t245*t64
    dval[44, 0] = t102*t246 + t212*t246
    dval[44, 1] = t109*t246 + t213*t246
    dval[44, 2] = Am2*t247 + t234*t75
    dval[44, 3] = Am3*t247 + t239*t75
    dval[44, 4] = t248*t74
    dval[45, 0] = t102*t249 + t212*t249
    dval[45, 1] = t109*t249 + t213*t249
    dval[45, 2] = Am0*t253 + t252*t73
    dval[45, 3] = Am1*t253 + t256*t73
    dval[45, 4] = t245*t78
    dval[46, 0] = t102*t257 + t212*t257
    dval[46, 1] = t109*t257 + t213*t257
    dval[46, 2] = Am2*t258 + t250*t75
    dval[46, 3] = Am3*t258 + t254*t75
    dval[46, 4] = t248*t76
    dval[47, 0] = t102*t259 + t212*t259
    dval[47, 1] = t109*t259 + t213*t259
    dval[47, 2] = t236*t260 + t251*t72
    dval[47, 3] = t241*t260 + t255*t72
    dval[47, 4] = t242*t77
    dval[48, 0] = t144*t232 + t215*t232
    dval[48, 1] = t146*t232 + t216*t232
    dval[48, 2] = t235*t79 + t236*t261
    dval[48, 3] = t240*t79 + t241*t261
    dval[48, 4] = t262*t68
    dval[49, 0] = t144*t243 + t215*t243
    dval[49, 1] = t146*t243 + t216*t243
    dval[49, 2] = Am0*t263 + t233*t80
    dval[49, 3] = Am1*t263 + t238*t80
    dval[49, 4] = t264*t64
    dval[50, 0] = t144*t246 + t215*t246
    dval[50, 1] = t146*t246 + t216*t246
    dval[50, 2] = Am2*t265 + t234*t81
    dval[50, 3] = Am3*t265 + t239*t81
    dval[50, 4] = t266*t74
    dval[51, 0] = t144*t249 + t215*t249
    dval[51, 1] = t146*t249 + t216*t249
    dval[51, 2] = Am0*t267 + t252*t80
    dval[51, 3] = Am1*t267 + t256*t80
    dval[51, 4] = t264*t78
    dval[52, 0] = t144*t257 + t215*t257
    dval[52, 1] = t146*t257 + t216*t257
    dval[52, 2] = Am2*t268 + t250*t81
    dval[52, 3] = Am3*t268 + t254*t81
    dval[52, 4] = t266*t76
    dval[53, 0] = t144*t259 + t215*t259
    dval[53, 1] = t146*t259 + t216*t259
    dval[53, 2] = t236*t269 + t251*t79
    dval[53, 3] = t241*t269 + t255*t79
    dval[53, 4] = t262*t77
    dval[54, 0] = t172*t232 + t218*t232
    dval[54, 1] = t174*t232 + t219*t232
    dval[54, 2] = t235*t82 + t236*t270
    dval[54, 3] = t240*t82 + t241*t270
    dval[54, 4] = t271*t68
    dval[55, 0] = t172*t243 + t218*t243
    dval[55, 1] = t174*t243 + t219*t243
    dval[55, 2] = Am0*t272 + t233*t83
    dval[55, 3] = Am1*t272 + t238*t83
    dval[55, 4] = t273*t64
    dval[56, 0] = t172*t246 + t218*t246
    dval[56, 1] = t174*t246 + t219*t246
    dval[56, 2] = Am2*t274 + t234*t84
    dval[56, 3] = Am3*t274 + t239*t84
    dval[56, 4] = t275*t74
    dval[57, 0] = t172*t249 + t218*t249
    dval[57, 1] = t174*t249 + t219*t249
    dval[57, 2] = Am0*t276 + t252*t83
    dval[57, 3] = Am1*t276 + t256*t83
    dval[57, 4] = t273*t78
    dval[58, 0] = t172*t257 + t218*t257
    dval[58, 1] = t174*t257 + t219*t257
    dval[58, 2] = Am2*t277 + t250*t84
    dval[58, 3] = Am3*t277 + t254*t84
    dval[58, 4] = t275*t76
    dval[59, 0] = t172*t259 + t218*t259
    dval[59, 1] = t174*t259 + t219*t259
    dval[59, 2] = t236*t278 + t251*t82
    dval[59, 3] = t241*t278 + t255*t82
    dval[59, 4] = t271*t77
    dval[60, 0] = t220*t232 + t221*t232
    dval[60, 1] = t222*t232 + t223*t232
    dval[60, 2] = t235*t85 + t236*t279
    dval[60, 3] = t240*t85 + t241*t279
    dval[60, 4] = t280*t68
    dval[61, 0] = t220*t243 + t221*t243
    dval[61, 1] = t222*t243 + t223*t243
    dval[61, 2] = Am0*t281 + t233*t86
    dval[61, 3] = Am1*t281 + t238*t86
    dval[61, 4] = t282*t64
    dval[62, 0] = t220*t246 + t221*t246
    dval[62, 1] = t222*t246 + t223*t246
    dval[62, 2] = Am2*t283 + t234*t87
    dval[62, 3] = Am3*t283 + t239*t87
    dval[62, 4] = t284*t74
    dval[63, 0] = t220*t249 + t221*t249
    dval[63, 1] = t222*t249 + t223*t249
    dval[63, 2] = Am0*t285 + t252*t86
    dval[63, 3] = Am1*t285 + t256*t86
    dval[63, 4] = t282*t78
    dval[64, 0] = t220*t257 + t221*t257
    dval[64, 1] = t222*t257 + t223*t257
    dval[64, 2] = Am2*t286 + t250*t87
    dval[64, 3] = Am3*t286 + t254*t87
    dval[64, 4] = t284*t76
    dval[65, 0] = t220*t259 + t221*t259
    dval[65, 1] = t222*t259 + t223*t259
    dval[65, 2] = t236*t287 + t251*t85
    dval[65, 3] = t241*t287 + t255*t85
    dval[65, 4] = t280*t77
    dval[66, 0] = t224*t232 + t225*t232
    dval[66, 1] = t226*t232 + t227*t232
    dval[66, 2] = t235*t88 + t236*t288
    dval[66, 3] = t240*t88 + t241*t288
    dval[66, 4] = t289*t68
    dval[67, 0] = t224*t243 + t225*t243
    dval[67, 1] = t226*t243 + t227*t243
    dval[67, 2] = Am0*t290 + t233*t89
    dval[67, 3] = Am1*t290 + t238*t89
    dval[67, 4] = t291*t64
    dval[68, 0] = t224*t246 + t225*t246
    dval[68, 1] = t226*t246 + t227*t246
    dval[68, 2] = Am2*t292 + t234*t90
    dval[68, 3] = Am3*t292 + t239*t90
    dval[68, 4] = t293*t74
    dval[69, 0] = t224*t249 + t225*t249
    dval[69, 1] = t226*t249 + t227*t249
    dval[69, 2] = Am0*t294 + t252*t89
    dval[69, 3] = Am1*t294 + t256*t89
    dval[69, 4] = t291*t78
    dval[70, 0] = t224*t257 + t225*t257
    dval[70, 1] = t226*t257 + t227*t257
    dval[70, 2] = Am2*t295 + t250*t90
    dval[70, 3] = Am3*t295 + t254*t90
    dval[70, 4] = t293*t76
    dval[71, 0] = t224*t259 + t225*t259
    dval[71, 1] = t226*t259 + t227*t259
    dval[71, 2] = t236*t296 + t251*t88
    dval[71, 3] = t241*t296 + t255*t88
    dval[71, 4] = t289*t77
    dval[72, 0] = t228*t232 + t229*t232
    dval[72, 1] = t230*t232 + t231*t232
    dval[72, 2] = t235*t91 + t236*t297
    dval[72, 3] = t240*t91 + t241*t297
    dval[72, 4] = t298*t68
    dval[73, 0] = t228*t243 + t229*t243
    dval[73, 1] = t230*t243 + t231*t243
    dval[73, 2] = Am0*t299 + t233*t92
    dval[73, 3] = Am1*t299 + t238*t92
    dval[73, 4] = t300*t64
    dval[74, 0] = t228*t246 + t229*t246
    dval[74, 1] = t230*t246 + t231*t246
    dval[74, 2] = Am2*t301 + t234*t93
    dval[74, 3] = Am3*t301 + t239*t93
    dval[74, 4] = t302*t74
    dval[75, 0] = t228*t249 + t229*t249
    dval[75, 1] = t230*t249 + t231*t249
    dval[75, 2] = Am0*t303 + t252*t92
    dval[75, 3] = Am1*t303 + t256*t92
    dval[75, 4] = t300*t78
    dval[76, 0] = t228*t257 + t229*t257
    dval[76, 1] = t230*t257 + t231*t257
    dval[76, 2] = Am2*t304 + t250*t93
    dval[76, 3] = Am3*t304 + t254*t93
    dval[76, 4] = t302*t76
    dval[77, 0] = t228*t259 + t229*t259
    dval[77, 1] = t230*t259 + t231*t259
    dval[77, 2] = t236*t305 + t251*t91
    dval[77, 3] = t241*t305 + t255*t91
    dval[77, 4] = t298*t77


@numba.njit(cache=True)
def point_moments_tri6_tri3_pieces(q, pmap, val, dval):
    """Increments of Me (6 x 6), De (6), Q (6 x 3) of a tri6 slave / tri3 master at one point of a piece pair, w N_i N_k, w N_i, w N_i Nm_l with the parent coordinates c + A xi of both pieces (pmap: cs, As row-major, cm, Am), and their derivatives w.r.t. (xi_s, eta_s, xi_m, eta_m, w)."""
    xi = q[0]
    eta = q[1]
    mxi = q[2]
    meta = q[3]
    w = q[4]
    cs0 = pmap[0]
    cs1 = pmap[1]
    As0 = pmap[2]
    As1 = pmap[3]
    As2 = pmap[4]
    As3 = pmap[5]
    cm0 = pmap[6]
    cm1 = pmap[7]
    Am0 = pmap[8]
    Am1 = pmap[9]
    Am2 = pmap[10]
    Am3 = pmap[11]
    t0 = As0*xi
    t1 = As1*eta
    t2 = 2*cs0 + 2*t0 + 2*t1 - 1
    t3 = As2*xi
    t4 = As3*eta
    t5 = 2*cs1 + 2*t3 + 2*t4
    t6 = -t2 - t5
    t7 = t6**2
    t8 = cs0 + t0 + t1
    t9 = cs1 + t3 + t4
    t10 = -t8 - t9 + 1
    t11 = t10**2
    t12 = t11*t7
    t13 = t2*t8
    t14 = t10*t6
    t15 = t14*w
    t16 = t13*t15
    t17 = t5 - 1
    t18 = t17*t9
    t19 = t15*t18
    t20 = 4*cs0 + 4*t0 + 4*t1
    t21 = 4*cs1 + 4*t3 + 4*t4
    t22 = -t20 - t21 + 4
    t23 = t22*t8
    t24 = t15*t23
    t25 = t20*t9
    t26 = t15*t25
    t27 = t11*t6
    t28 = t21*t27
    t29 = t28*w
    t30 = t8**2
    t31 = t2**2
    t32 = t30*t31
    t33 = t13*w
    t34 = t18*t33
    t35 = t2*t30
    t36 = t22*t35
    t37 = t36*w
    t38 = t25*t33
    t39 = t10*t21
    t40 = t33*t39
    t41 = t9**2
    t42 = t17**2
    t43 = t41*t42
    t44 = t18*w
    t45 = t23*t44
    t46 = t17*t41
    t47 = t20*t46
    t48 = t47*w
    t49 = t39*t44
    t50 = t22**2
    t51 = t30*t50
    t52 = t23*w
    t53 = t25*t52
    t54 = t39*t52
    t55 = t20**2
    t56 = t41*t55
    t57 = t25*w
    t58 = t39*t57
    t59 = t21**2
    t60 = t11*t59
    t61 = t39*w
    t62 = Am0*mxi + Am1*meta + cm0
    t63 = Am2*mxi + Am3*meta + cm1
    t64 = -t62 - t63 + 1
    t65 = 4*As0
    t66 = 4*As2
    t67 = -t65 - t66
    t68 = t27*w
    t69 = 2*As0
    t70 = 2*As2
    t71 = -t69 - t70
    t72 = t10*w
    t73 = t71*t72
    t74 = 4*As1
    t75 = 4*As3
    t76 = -t74 - t75
    t77 = 2*As1
    t78 = 2*As3
    t79 = -t77 - t78
    t80 = t72*t79
    t81 = t10*t33
    t82 = -As0 - As2
    t83 = t33*t6
    t84 = t15*t8
    t85 = t15*t2
    t86 = As0*t85 + t69*t84 + t71*t81 + t82*t83
    t87 = -As1 - As3
    t88 = As1*t85 + t77*t84 + t79*t81 + t83*t87
    t89 = t13*t14
    t90 = t10*t44
    t91 = t44*t6
    t92 = t15*t9
    t93 = t15*t17
    t94 = As2*t93 + t70*t92 + t71*t90 + t82*t91
    t95 = As3*t93 + t78*t92 + t79*t90 + t87*t91
    t96 = t14*t18
    t97 = t10*t52
    t98 = t52*t6
    t99 = t15*t22
    t100 = As0*t99 + t67*t84 + t71*t97 + t82*t98
    t101 = As1*t99 + t76*t84 + t79*t97 + t87*t98
    t102 = t14*t23
    t103 = t10*t57
    t104 = t57*t6
    t105 = t15*t20
    t106 = As2*t105 + t103*t71 + t104*t82 + t65*t92
    t107 = As3*t105 + t103*t79 + t104*t87 + t74*t92
    t108 = t14*t25
    t109 = t21*w
    t110 = t109*t11
    t111 = t15*t21
    t112 = t110*t71 + t111*t71 + t66*t68
    t113 = t110*t79 + t111*t79 + t68*t75
    t114 = t8*w
    t115 = t114*t69
    t116 = t35*w
    t117 = t114*t77
    t118 = t44*t8
    t119 = t33*t9
    t120 = t2*t44
    t121 = t17*t33
    t122 = As0*t120 + As2*t121 + t118*t69 + t119*t70
    t123 = As1*t120 + As3*t121 + t118*t77 + t119*t78
    t124 = t13*t18
    t125 = t22*w
    t126 = t125*t30
    t127 = t22*t33
    t128 = t116*t67 + t126*t69 + t127*t69
    t129 = t116*t76 + t126*t77 + t127*t77
    t130 = t57*t8
    t131 = t2*t57
    t132 = t20*t33
    t133 = As0*t131 + As2*t132 + t119*t65 + t130*t69
    t134 = As1*t131 + As3*t132 + t119*t74 + t130*t77
    t135 = t13*t25
    t136 = t21*t33
    t137 = t61*t8
    t138 = t2*t61
    t139 = As0*t138 + t136*t82 + t137*t69 + t66*t81
    t140 = As1*t138 + t136*t87 + t137*t77 + t75*t81
    t141 = t13*t39
    t142 = t9*w
    t143 = t142*t70
    t144 = t46*w
    t145 = t142*t78
    t146 = t52*t9
    t147 = t22*t44
    t148 = t17*t52
    t149 = As0*t147 + As2*t148 + t118*t67 + t146*t70
    t150 = As1*t147 + As3*t148 + t118*t76 + t146*t78
    t151 = t18*t23
    t152 = t20*w
    t153 = t152*t41
    t154 = t20*t44
    t155 = t144*t65 + t153*t70 + t154*t70
    t156 = t144*t74 + t153*t78 + t154*t78
    t157 = t21*t44
    t158 = t61*t9
    t159 = t17*t61
    t160 = As2*t159 + t157*t82 + t158*t70 + t66*t90
    t161 = As3*t159 + t157*t87 + t158*t78 + t75*t90
    t162 = t18*t39
    t163 = 8*As0
    t164 = 8*As2
    t165 = 8*As1
    t166 = 8*As3
    t167 = t22*t57
    t168 = t20*t52
    t169 = As0*t167 + As2*t168 + t130*t67 + t146*t65
    t170 = As1*t167 + As3*t168 + t130*t76 + t146*t74
    t171 = t23*t25
    t172 = t21*t52
    t173 = t22*t61
    t174 = As0*t173 + t137*t67 + t172*t82 + t66*t97
    t175 = As1*t173 + t137*t76 + t172*t87 + t75*t97
    t176 = t23*t39
    t177 = t21*t57
    t178 = t20*t61
    t179 = As2*t178 + t103*t66 + t158*t65 + t177*t82
    t180 = As3*t178 + t103*t75 + t158*t74 + t177*t87
    t181 = t25*t39
    t182 = t6*w
    t183 = t182*t82
    t184 = t182*t87
    t185 = t2*w
    t186 = As0*t185
    t187 = As1*t185
    t188 = t17*w
    t189 = As2*t188
    t190 = As3*t188
    t191 = t114*t67
    t192 = As0*t125
    t193 = t114*t76
    t194 = As1*t125
    t195 = t142*t65
    t196 = As2*t152
    t197 = t142*t74
    t198 = As3*t152
    t199 = t109*t82
    t200 = t66*t72
    t201 = t109*t87
    t202 = t72*t75
    t203 = -Am0 - Am2
    t204 = -Am1 - Am3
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
    dval[21, 2] = 0.0
    dval[21, 3] = 0.0
    dval[22, 2] = 0.0
    dval[22, 3] = 0.0
    dval[23, 2] = 0.0
    dval[23, 3] = 0.0
    dval[24, 2] = 0.0
    dval[24, 3] = 0.0
    dval[25, 2] = 0.0
    dval[25, 3] = 0.0
    dval[26, 2] = 0.0
    dval[26, 3] = 0.0
    dval[27, 2] = 0.0
    dval[27, 3] = 0.0
    dval[28, 2] = 0.0
    dval[28, 3] = 0.0
    dval[29, 2] = 0.0
    dval[29, 3] = 0.0
    dval[30, 2] = 0.0
    dval[30, 3] = 0.0
    dval[31, 2] = 0.0
    dval[31, 3] = 0.0
    dval[32, 2] = 0.0
    dval[32, 3] = 0.0
    dval[33, 2] = 0.0
    dval[33, 3] = 0.0
    dval[34, 2] = 0.0
    dval[34, 3] = 0.0
    dval[35, 2] = 0.0
    dval[35, 3] = 0.0
    dval[36, 2] = 0.0
    dval[36, 3] = 0.0
    dval[37, 2] = 0.0
    dval[37, 3] = 0.0
    dval[38, 2] = 0.0
    dval[38, 3] = 0.0
    dval[39, 2] = 0.0
    dval[39, 3] = 0.0
    dval[40, 2] = 0.0
    dval[40, 3] = 0.0
    dval[41, 2] = 0.0
    dval[41, 3] = 0.0
    val[0] = t12*w
    val[1] = t16
    val[2] = t19
    val[3] = t24
    val[4] = t26
    val[5] = t29
    val[6] = t16
    val[7] = t32*w
    val[8] = t34
    val[9] = t37
    val[10] = t38
    val[11] = t40
    val[12] = t19
    val[13] = t34
    val[14] = t43*w
    val[15] = t45
    val[16] = t48
    val[17] = t49
    val[18] = t24
    val[19] = t37
    val[20] = t45
    val[21] = t51*w
    val[22] = t53
    val[23] = t54
    val[24] = t26
    val[25] = t38
    val[26] = t48
    val[27] = t53
    val[28] = t56*w
    val[29] = t58
    val[30] = t29
    val[31] = t40
    val[32] = t49
    val[33] = t54
    val[34] = t58
    val[35] = t60*w
    val[36] = t15
    val[37] = t33
    val[38] = t44
    val[39] = t52
    val[40] = t57
    val[41] = t61
    val[42] = t15*t64
    val[43] = t15*t62
    val[44] = t15*t63
    val[45] = t33*t64
    val[46] = t33*t62
    val[47] = t33*t63
    val[48] = t44*t64
    val[49] = t44*t62
    val[50] = t44*t63
    val[51] = t52*t64
    val[52] = t52*t62
    val[53] = t52*t63
    val[54] = t57*t64
    val[55] = t57*t62
    val[56] = t57*t63
    val[57] = t61*t64
    val[58] = t61*t62
    val[59] = t61*t63
    dval[0, 0] = t67*t68 + t7*t73
    dval[0, 1] = t68*t76 + t7*t80
    dval[0, 4] = t12
    dval[1, 0] = t86
    dval[1, 1] = t88
    dval[1, 4] = t89
    dval[2, 0] = t94
    dval[2, 1] = t95
    dval[2, 4] = t96
    dval[3, 0] = t100
    dval[3, 1] = t101
    dval[3, 4] = t102
    dval[4, 0] = t106
    dval[4, 1] = t107
    dval[4, 4] = t108
    dval[5, 0] = t112
    dval[5, 1] = t113
    dval[5, 4] = t28
    dval[6, 0] = t86
    dval[6, 1] = t88
    dval[6, 4] = t89
    dval[7, 0] = t115*t31 + t116*t65
    dval[7, 1] = t116*t74 + t117*t31
    dval[7, 4] = t32
    dval[8, 0] = t122
    dval[8, 1] = t123
    dval[8, 4] = t124
    dval[9, 0] = t128
    dval[9, 1] = t129
    dval[9, 4] = t36
    dval[10, 0] = t133
    dval[10, 1] = t134
    dval[10, 4] = t135
    dval[11, 0] = t139
    dval[11, 1] = t140
    dval[11, 4] = t141
    dval[12, 0] = t94
    dval[12, 1] = t95
    dval[12, 4] = t96
    dval[13, 0] = t122
    dval[13, 1] = t123
    dval[13, 4] = t124
    dval[14, 0] = t143*t42 + t144*t66
    dval[14, 1] = t144*t75 + t145*t42
    dval[14, 4] = t43
    dval[15, 0] = t149
    dval[15, 1] = t150
    dval[15, 4] = t151
    dval[16, 0] = t155
    dval[16, 1] = t156
    dval[16, 4] = t47
    dval[17, 0] = t160
    dval[17, 1] = t161
    dval[17, 4] = t162
    dval[18, 0] = t100
    dval[18, 1] = t101
    dval[18, 4] = t102
    dval[19, 0] = t128
    dval[19, 1] = t129
    dval[19, 4] = t36
    dval[20, 0] = t149
    dval[20, 1] = t150
    dval[20, 4] = t151
    dval[21, 0] = t115*t50 + t126*(-t163 - t164)
    dval[21, 1] = t117*t50 + t126*(-t165 - t166)
    dval[21, 4] = t51
    dval[22, 0] = t169
    dval[22, 1] = t170
    dval[22, 4] = t171
    dval[23, 0] = t174
    dval[23, 1] = t175
    dval[23, 4] = t176
    dval[24, 0] = t106
    dval[24, 1] = t107
    dval[24, 4] = t108
    dval[25, 0] = t133
    dval[25, 1] = t134
    dval[25, 4] = t135
    dval[26, 0] = t155
    dval[26, 1] = t156
    dval[26, 4] = t47
    dval[27, 0] = t169
    dval[27, 1] = t170
    dval[27, 4] = t171
    dval[28, 0] = t143*t55 + t153*t163
    dval[28, 1] = t145*t55 + t153*t165
    dval[28, 4] = t56
    dval[29, 0] = t179
    dval[29, 1] = t180
    dval[29, 4] = t181
    dval[30, 0] = t112
    dval[30, 1] = t113
    dval[30, 4] = t28
    dval[31, 0] = t139
    dval[31, 1] = t140
    dval[31, 4] = t141
    dval[32, 0] = t160
    dval[32, 1] = t161
    dval[32, 4] = t162
    dval[33, 0] = t174
    dval[33, 1] = t175
    dval[33, 4] = t176
    dval[34, 0] = t179
    dval[34, 1] = t180
    dval[34, 4] = t181
    dval[35, 0] = t110*t164 + t59*t73
    dval[35, 1] = t110*t166 + t59*t80
    dval[35, 4] = t60
    dval[36, 0] = t183 + t73
    dval[36, 1] = t184 + t80
    dval[36, 4] = t14
    dval[37, 0] = t115 + t186
    dval[37, 1] = t117 + t187
    dval[37, 4] = t13
    dval[38, 0] = t143 + t189
    dval[38, 1] = t145 + t190
    dval[38, 4] = t18
    dval[39, 0] = t191 + t192
    dval[39, 1] = t193 + t194
    dval[39, 4] = t23
    dval[40, 0] = t195 + t196
    dval[40, 1] = t197 + t198
    dval[40, 4] = t25
    dval[41, 0] = t199 + t200
    dval[41, 1] = t201 + t202
    dval[41, 4] = t39
    dval[42, 0] = t183*t64 + t64*t73
    dval[42, 1] = t184*t64 + t64*t80
    dval[42, 2] = t15*t203
    dval[42, 3] = t15*t204
    dval[42, 4] = t14*t64
    dval[43, 0] = t183*t62 + t62*t73
    dval[43, 1] = t184*t62 + t62*t80
    dval[43, 2] = Am0*t15
    dval[43, 3] = Am1*t15
    dval[43, 4] = t14*t62
    dval[44, 0] = t183*t63 + t63*t73
    dval[44, 1] = t184*t63 + t63*t80
    dval[44, 2] = Am2*t15
    dval[44, 3] = Am3*t15
    dval[44, 4] = t14*t63
    dval[45, 0] = t115*t64 + t186*t64
    dval[45, 1] = t117*t64 + t187*t64
    dval[45, 2] = t203*t33
    dval[45, 3] = t204*t33
    dval[45, 4] = t13*t64
    dval[46, 0] = t115*t62 + t186*t62
    dval[46, 1] = t117*t62 + t187*t62
    dval[46, 2] = Am0*t33
    dval[46, 3] = Am1*t33
    dval[46, 4] = t13*t62
    dval[47, 0] = t115*t63 + t186*t63
    dval[47, 1] = t117*t63 + t187*t63
    dval[47, 2] = Am2*t33
    dval[47, 3] = Am3*t33
    dval[47, 4] = t13*t63
    dval[48, 0] = t143*t64 + t189*t64
    dval[48, 1] = t145*t64 + t190*t64
    dval[48, 2] = t203*t44
    dval[48, 3] = t204*t44
    dval[48, 4] = t18*t64
    dval[49, 0] = t143*t62 + t189*t62
    dval[49, 1] = t145*t62 + t190*t62
    dval[49, 2] = Am0*t44
    dval[49, 3] = Am1*t44
    dval[49, 4] = t18*t62
    dval[50, 0] = t143*t63 + t189*t63
    dval[50, 1] = t145*t63 + t190*t63
    dval[50, 2] = Am2*t44
    dval[50, 3] = Am3*t44
    dval[50, 4] = t18*t63
    dval[51, 0] = t191*t64 + t192*t64
    dval[51, 1] = t193*t64 + t194*t64
    dval[51, 2] = t203*t52
    dval[51, 3] = t204*t52
    dval[51, 4] = t23*t64
    dval[52, 0] = t191*t62 + t192*t62
    dval[52, 1] = t193*t62 + t194*t62
    dval[52, 2] = Am0*t52
    dval[52, 3] = Am1*t52
    dval[52, 4] = t23*t62
    dval[53, 0] = t191*t63 + t192*t63
    dval[53, 1] = t193*t63 + t194*t63
    dval[53, 2] = Am2*t52
    dval[53, 3] = Am3*t52
    dval[53, 4] = t23*t63
    dval[54, 0] = t195*t64 + t196*t64
    dval[54, 1] = t197*t64 + t198*t64
    dval[54, 2] = t203*t57
    dval[54, 3] = t204*t57
    dval[54, 4] = t25*t64
    dval[55, 0] = t195*t62 + t196*t62
    dval[55, 1] = t197*t62 + t198*t62
    dval[55, 2] = Am0*t57
    dval[55, 3] = Am1*t57
    dval[55, 4] = t25*t62
    dval[56, 0] = t195*t63 + t196*t63
    dval[56, 1] = t197*t63 + t198*t63
    dval[56, 2] = Am2*t57
    dval[56, 3] = Am3*t57
    dval[56, 4] = t25*t63
    dval[57, 0] = t199*t64 + t200*t64
    dval[57, 1] = t201*t64 + t202*t64
    dval[57, 2] = t203*t61
    dval[57, 3] = t204*t61
    dval[57, 4] = t39*t64
    dval[58, 0] = t199*t62 + t200*t62
    dval[58, 1] = t201*t62 + t202*t62
    dval[58, 2] = Am0*t61
    dval[58, 3] = Am1*t61
    dval[58, 4] = t39*t62
    dval[59, 0] = t199*t63 + t200*t63
    dval[59, 1] = t201*t63 + t202*t63
    dval[59, 2] = Am2*t61
    dval[59, 3] = Am3*t61
    dval[59, 4] = t39*t63


@numba.njit(cache=True)
def point_moments_tri3_tri6_pieces(q, pmap, val, dval):
    """Increments of Me (3 x 3), De (3), Q (3 x 6) of a tri3 slave / tri6 master at one point of a piece pair, w N_i N_k, w N_i, w N_i Nm_l with the parent coordinates c + A xi of both pieces (pmap: cs, As row-major, cm, Am), and their derivatives w.r.t. (xi_s, eta_s, xi_m, eta_m, w)."""
    xi = q[0]
    eta = q[1]
    mxi = q[2]
    meta = q[3]
    w = q[4]
    cs0 = pmap[0]
    cs1 = pmap[1]
    As0 = pmap[2]
    As1 = pmap[3]
    As2 = pmap[4]
    As3 = pmap[5]
    cm0 = pmap[6]
    cm1 = pmap[7]
    Am0 = pmap[8]
    Am1 = pmap[9]
    Am2 = pmap[10]
    Am3 = pmap[11]
    t0 = As0*xi + As1*eta + cs0
    t1 = As2*xi + As3*eta + cs1
    t2 = -t0 - t1 + 1
    t3 = t2**2
    t4 = t2*w
    t5 = t0*t4
    t6 = t1*t4
    t7 = t0**2
    t8 = t0*w
    t9 = t1*t8
    t10 = t1**2
    t11 = t1*w
    t12 = Am0*mxi
    t13 = Am1*meta
    t14 = 2*cm0 + 2*t12 + 2*t13 - 1
    t15 = Am2*mxi
    t16 = Am3*meta
    t17 = 2*cm1 + 2*t15 + 2*t16
    t18 = -t14 - t17
    t19 = cm0 + t12 + t13
    t20 = cm1 + t15 + t16
    t21 = -t19 - t20 + 1
    t22 = t21*t4
    t23 = t19*t4
    t24 = t17 - 1
    t25 = t20*t4
    t26 = 4*cm0 + 4*t12 + 4*t13
    t27 = 4*cm1 + 4*t15 + 4*t16
    t28 = -t26 - t27 + 4
    t29 = t21*t8
    t30 = t19*t8
    t31 = t20*t8
    t32 = t11*t21
    t33 = t11*t19
    t34 = t11*t20
    t35 = 2*As0
    t36 = 2*As2
    t37 = 2*As1
    t38 = 2*As3
    t39 = -As0 - As2
    t40 = As0*t4 + t39*t8
    t41 = -As1 - As3
    t42 = As1*t4 + t41*t8
    t43 = t0*t2
    t44 = As2*t4 + t11*t39
    t45 = As3*t4 + t11*t41
    t46 = t1*t2
    t47 = As0*t11 + As2*t8
    t48 = As1*t11 + As3*t8
    t49 = t0*t1
    t50 = t39*w
    t51 = t41*w
    t52 = As0*w
    t53 = As1*w
    t54 = As2*w
    t55 = As3*w
    t56 = t18*t21
    t57 = 2*Am0
    t58 = 2*Am2
    t59 = -t57 - t58
    t60 = -Am0 - Am2
    t61 = t18*t4
    t62 = 2*Am1
    t63 = 2*Am3
    t64 = -t62 - t63
    t65 = -Am1 - Am3
    t66 = t2*t21
    t67 = t14*t19
    t68 = t14*t4
    t69 = t19*t2
    t70 = t20*t24
    t71 = t24*t4
    t72 = t2*t20
    t73 = t19*t28
    t74 = 4*Am0
    t75 = 4*Am2
    t76 = -t74 - t75
    t77 = t28*t4
    t78 = 4*Am1
    t79 = 4*Am3
    t80 = -t78 - t79
    t81 = t20*t26
    t82 = t26*t4
    t83 = t21*t27
    t84 = t27*t4
    t85 = t18*t8
    t86 = t0*t21
    t87 = t14*t8
    t88 = t0*t19
    t89 = t24*t8
    t90 = t0*t20
    t91 = t28*t8
    t92 = t26*t8
    t93 = t27*t8
    t94 = t11*t18
    t95 = t1*t21
    t96 = t11*t14
    t97 = t1*t19
    t98 = t11*t24
    t99 = t1*t20
    t100 = t11*t28
    t101 = t11*t26
    t102 = t11*t27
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
    val[0] = t3*w
    val[1] = t5
    val[2] = t6
    val[3] = t5
    val[4] = t7*w
    val[5] = t9
    val[6] = t6
    val[7] = t9
    val[8] = t10*w
    val[9] = t4
    val[10] = t8
    val[11] = t11
    val[12] = t18*t22
    val[13] = t14*t23
    val[14] = t24*t25
    val[15] = t23*t28
    val[16] = t25*t26
    val[17] = t22*t27
    val[18] = t18*t29
    val[19] = t14*t30
    val[20] = t24*t31
    val[21] = t28*t30
    val[22] = t26*t31
    val[23] = t27*t29
    val[24] = t18*t32
    val[25] = t14*t33
    val[26] = t24*t34
    val[27] = t28*t33
    val[28] = t26*t34
    val[29] = t27*t32
    dval[0, 0] = t4*(-t35 - t36)
    dval[0, 1] = t4*(-t37 - t38)
    dval[0, 4] = t3
    dval[1, 0] = t40
    dval[1, 1] = t42
    dval[1, 4] = t43
    dval[2, 0] = t44
    dval[2, 1] = t45
    dval[2, 4] = t46
    dval[3, 0] = t40
    dval[3, 1] = t42
    dval[3, 4] = t43
    dval[4, 0] = t35*t8
    dval[4, 1] = t37*t8
    dval[4, 4] = t7
    dval[5, 0] = t47
    dval[5, 1] = t48
    dval[5, 4] = t49
    dval[6, 0] = t44
    dval[6, 1] = t45
    dval[6, 4] = t46
    dval[7, 0] = t47
    dval[7, 1] = t48
    dval[7, 4] = t49
    dval[8, 0] = t11*t36
    dval[8, 1] = t11*t38
    dval[8, 4] = t10
    dval[9, 0] = t50
    dval[9, 1] = t51
    dval[9, 4] = t2
    dval[10, 0] = t52
    dval[10, 1] = t53
    dval[10, 4] = t0
    dval[11, 0] = t54
    dval[11, 1] = t55
    dval[11, 4] = t1
    dval[12, 0] = t50*t56
    dval[12, 1] = t51*t56
    dval[12, 2] = t22*t59 + t60*t61
    dval[12, 3] = t22*t64 + t61*t65
    dval[12, 4] = t18*t66
    dval[13, 0] = t50*t67
    dval[13, 1] = t51*t67
    dval[13, 2] = Am0*t68 + t23*t57
    dval[13, 3] = Am1*t68 + t23*t62
    dval[13, 4] = t14*t69
    dval[14, 0] = t50*t70
    dval[14, 1] = t51*t70
    dval[14, 2] = Am2*t71 + t25*t58
    dval[14, 3] = Am3*t71 + t25*t63
    dval[14, 4] = t24*t72
    dval[15, 0] = t50*t73
    dval[15, 1] = t51*t73
    dval[15, 2] = Am0*t77 + t23*t76
    dval[15, 3] = Am1*t77 + t23*t80
    dval[15, 4] = t28*t69
    dval[16, 0] = t50*t81
    dval[16, 1] = t51*t81
    dval[16, 2] = Am2*t82 + t25*t74
    dval[16, 3] = Am3*t82 + t25*t78
    dval[16, 4] = t26*t72
    dval[17, 0] = t50*t83
    dval[17, 1] = t51*t83
    dval[17, 2] = t22*t75 + t60*t84
    dval[17, 3] = t22*t79 + t65*t84
    dval[17, 4] = t27*t66
    dval[18, 0] = t52*t56
    dval[18, 1] = t53*t56
    dval[18, 2] = t29*t59 + t60*t85
    dval[18, 3] = t29*t64 + t65*t85
    dval[18, 4] = t18*t86
    dval[19, 0] = t52*t67
    dval[19, 1] = t53*t67
    dval[19, 2] = Am0*t87 + t30*t57
    dval[19, 3] = Am1*t87 + t30*t62
    dval[19, 4] = t14*t88
    dval[20, 0] = t52*t70
    dval[20, 1] = t53*t70
    dval[20, 2] = Am2*t89 + t31*t58
    dval[20, 3] = Am3*t89 + t31*t63
    dval[20, 4] = t24*t90
    dval[21, 0] = t52*t73
    dval[21, 1] = t53*t73
    dval[21, 2] = Am0*t91 + t30*t76
    dval[21, 3] = Am1*t91 + t30*t80
    dval[21, 4] = t28*t88
    dval[22, 0] = t52*t81
    dval[22, 1] = t53*t81
    dval[22, 2] = Am2*t92 + t31*t74
    dval[22, 3] = Am3*t92 + t31*t78
    dval[22, 4] = t26*t90
    dval[23, 0] = t52*t83
    dval[23, 1] = t53*t83
    dval[23, 2] = t29*t75 + t60*t93
    dval[23, 3] = t29*t79 + t65*t93
    dval[23, 4] = t27*t86
    dval[24, 0] = t54*t56
    dval[24, 1] = t55*t56
    dval[24, 2] = t32*t59 + t60*t94
    dval[24, 3] = t32*t64 + t65*t94
    dval[24, 4] = t18*t95
    dval[25, 0] = t54*t67
    dval[25, 1] = t55*t67
    dval[25, 2] = Am0*t96 + t33*t57
    dval[25, 3] = Am1*t96 + t33*t62
    dval[25, 4] = t14*t97
    dval[26, 0] = t54*t70
    dval[26, 1] = t55*t70
    dval[26, 2] = Am2*t98 + t34*t58
    dval[26, 3] = Am3*t98 + t34*t63
    dval[26, 4] = t24*t99
    dval[27, 0] = t54*t73
    dval[27, 1] = t55*t73
    dval[27, 2] = Am0*t100 + t33*t76
    dval[27, 3] = Am1*t100 + t33*t80
    dval[27, 4] = t28*t97
    dval[28, 0] = t54*t81
    dval[28, 1] = t55*t81
    dval[28, 2] = Am2*t101 + t34*t74
    dval[28, 3] = Am3*t101 + t34*t78
    dval[28, 4] = t26*t99
    dval[29, 0] = t54*t83
    dval[29, 1] = t55*t83
    dval[29, 2] = t102*t60 + t32*t75
    dval[29, 3] = t102*t65 + t32*t79
    dval[29, 4] = t27*t95


@numba.njit(cache=True)
def point_moments_tri6_tri6_pieces_val(q, pmap, val):
    """Increments of Me (6 x 6), De (6), Q (6 x 6) of a tri6 slave / tri6 master at one point of a piece pair, w N_i N_k, w N_i, w N_i Nm_l with the parent coordinates c + A xi of both pieces (pmap: cs, As row-major, cm, Am), and their derivatives w.r.t. (xi_s, eta_s, xi_m, eta_m, w). Values only: the derivative output is left out."""
    xi = q[0]
    eta = q[1]
    mxi = q[2]
    meta = q[3]
    w = q[4]
    cs0 = pmap[0]
    cs1 = pmap[1]
    As0 = pmap[2]
    As1 = pmap[3]
    As2 = pmap[4]
    As3 = pmap[5]
    cm0 = pmap[6]
    cm1 = pmap[7]
    Am0 = pmap[8]
    Am1 = pmap[9]
    Am2 = pmap[10]
    Am3 = pmap[11]
    t0 = As0*xi
    t1 = As1*eta
    t2 = 2*cs0 + 2*t0 + 2*t1 - 1
    t3 = As2*xi
    t4 = As3*eta
    t5 = 2*cs1 + 2*t3 + 2*t4
    t6 = -t2 - t5
    t7 = cs0 + t0 + t1
    t8 = cs1 + t3 + t4
    t9 = -t7 - t8 + 1
    t10 = t9**2*w
    t11 = t9*w
    t12 = t11*t6
    t13 = t12*t7
    t14 = t13*t2
    t15 = t5 - 1
    t16 = t12*t8
    t17 = t15*t16
    t18 = 4*cs0 + 4*t0 + 4*t1
    t19 = 4*cs1 + 4*t3 + 4*t4
    t20 = -t18 - t19 + 4
    t21 = t13*t20
    t22 = t16*t18
    t23 = t10*t19*t6
    t24 = t7**2*w
    t25 = t7*w
    t26 = t2*t25
    t27 = t26*t8
    t28 = t15*t27
    t29 = t2*t20*t24
    t30 = t18*t27
    t31 = t11*t19
    t32 = t31*t7
    t33 = t2*t32
    t34 = t8**2*w
    t35 = t20*t25
    t36 = t15*t8
    t37 = t35*t36
    t38 = t15*t18*t34
    t39 = t31*t36
    t40 = t18*t8
    t41 = t35*t40
    t42 = t20*t32
    t43 = t31*t40
    t44 = t8*w
    t45 = t15*t44
    t46 = t18*t44
    t47 = Am0*mxi
    t48 = Am1*meta
    t49 = 2*cm0 + 2*t47 + 2*t48 - 1
    t50 = Am2*mxi
    t51 = Am3*meta
    t52 = 2*cm1 + 2*t50 + 2*t51
    t53 = -t49 - t52
    t54 = cm0 + t47 + t48
    t55 = cm1 + t50 + t51
    t56 = -t54 - t55 + 1
    t57 = t12*t56
    t58 = t12*t54
    t59 = t52 - 1
    t60 = t12*t55
    t61 = 4*cm0 + 4*t47 + 4*t48
    t62 = 4*cm1 + 4*t50 + 4*t51
    t63 = -t61 - t62 + 4
    t64 = t26*t56
    t65 = t26*t54
    t66 = t26*t55
    t67 = t45*t56
    t68 = t45*t54
    t69 = t45*t55
    t70 = t35*t56
    t71 = t35*t54
    t72 = t35*t55
    t73 = t46*t56
    t74 = t46*t54
    t75 = t46*t55
    t76 = t31*t56
    t77 = t31*t54
    t78 = t31*t55
    val[0] = t10*t6**2
    val[1] = t14
    val[2] = t17
    val[3] = t21
    val[4] = t22
    val[5] = t23
    val[6] = t14
    val[7] = t2**2*t24
    val[8] = t28
    val[9] = t29
    val[10] = t30
    val[11] = t33
    val[12] = t17
    val[13] = t28
    val[14] = t15**2*t34
    val[15] = t37
    val[16] = t38
    val[17] = t39
    val[18] = t21
    val[19] = t29
    val[20] = t37
    val[21] = t20**2*t24
    val[22] = t41
    val[23] = t42
    val[24] = t22
    val[25] = t30
    val[26] = t38
    val[27] = t41
    val[28] = t18**2*t34
    val[29] = t43
    val[30] = t23
    val[31] = t33
    val[32] = t39
    val[33] = t42
    val[34] = t43
    val[35] = t10*t19**2
    val[36] = t12
    val[37] = t26
    val[38] = t45
    val[39] = t35
    val[40] = t46
    val[41] = t31
    val[42] = t53*t57
    val[43] = t49*t58
    val[44] = t59*t60
    val[45] = t58*t63
    val[46] = t60*t61
    val[47] = t57*t62
    val[48] = t53*t64
    val[49] = t49*t65
    val[50] = t59*t66
    val[51] = t63*t65
    val[52] = t61*t66
    val[53] = t62*t64
    val[54] = t53*t67
    val[55] = t49*t68
    val[56] = t59*t69
    val[57] = t63*t68
    val[58] = t61*t69
    val[59] = t62*t67
    val[60] = t53*t70
    val[61] = t49*t71
    val[62] = t59*t72
    val[63] = t63*t71
    val[64] = t61*t72
    val[65] = t62*t70
    val[66] = t53*t73
    val[67] = t49*t74
    val[68] = t59*t75
    val[69] = t63*t74
    val[70] = t61*t75
    val[71] = t62*t73
    val[72] = t53*t76
    val[73] = t49*t77
    val[74] = t59*t78
    val[75] = t63*t77
    val[76] = t61*t78
    val[77] = t62*t76


@numba.njit(cache=True)
def point_moments_tri6_tri3_pieces_val(q, pmap, val):
    """Increments of Me (6 x 6), De (6), Q (6 x 3) of a tri6 slave / tri3 master at one point of a piece pair, w N_i N_k, w N_i, w N_i Nm_l with the parent coordinates c + A xi of both pieces (pmap: cs, As row-major, cm, Am), and their derivatives w.r.t. (xi_s, eta_s, xi_m, eta_m, w). Values only: the derivative output is left out."""
    xi = q[0]
    eta = q[1]
    mxi = q[2]
    meta = q[3]
    w = q[4]
    cs0 = pmap[0]
    cs1 = pmap[1]
    As0 = pmap[2]
    As1 = pmap[3]
    As2 = pmap[4]
    As3 = pmap[5]
    cm0 = pmap[6]
    cm1 = pmap[7]
    Am0 = pmap[8]
    Am1 = pmap[9]
    Am2 = pmap[10]
    Am3 = pmap[11]
    t0 = As0*xi
    t1 = As1*eta
    t2 = 2*cs0 + 2*t0 + 2*t1 - 1
    t3 = As2*xi
    t4 = As3*eta
    t5 = 2*cs1 + 2*t3 + 2*t4
    t6 = -t2 - t5
    t7 = cs0 + t0 + t1
    t8 = cs1 + t3 + t4
    t9 = -t7 - t8 + 1
    t10 = t9**2*w
    t11 = t9*w
    t12 = t11*t6
    t13 = t12*t7
    t14 = t13*t2
    t15 = t5 - 1
    t16 = t12*t8
    t17 = t15*t16
    t18 = 4*cs0 + 4*t0 + 4*t1
    t19 = 4*cs1 + 4*t3 + 4*t4
    t20 = -t18 - t19 + 4
    t21 = t13*t20
    t22 = t16*t18
    t23 = t10*t19*t6
    t24 = t7**2*w
    t25 = t7*w
    t26 = t2*t25
    t27 = t26*t8
    t28 = t15*t27
    t29 = t2*t20*t24
    t30 = t18*t27
    t31 = t11*t19
    t32 = t31*t7
    t33 = t2*t32
    t34 = t8**2*w
    t35 = t20*t25
    t36 = t15*t8
    t37 = t35*t36
    t38 = t15*t18*t34
    t39 = t31*t36
    t40 = t18*t8
    t41 = t35*t40
    t42 = t20*t32
    t43 = t31*t40
    t44 = t8*w
    t45 = t15*t44
    t46 = t18*t44
    t47 = Am0*mxi + Am1*meta + cm0
    t48 = Am2*mxi + Am3*meta + cm1
    t49 = -t47 - t48 + 1
    val[0] = t10*t6**2
    val[1] = t14
    val[2] = t17
    val[3] = t21
    val[4] = t22
    val[5] = t23
    val[6] = t14
    val[7] = t2**2*t24
    val[8] = t28
    val[9] = t29
    val[10] = t30
    val[11] = t33
    val[12] = t17
    val[13] = t28
    val[14] = t15**2*t34
    val[15] = t37
    val[16] = t38
    val[17] = t39
    val[18] = t21
    val[19] = t29
    val[20] = t37
    val[21] = t20**2*t24
    val[22] = t41
    val[23] = t42
    val[24] = t22
    val[25] = t30
    val[26] = t38
    val[27] = t41
    val[28] = t18**2*t34
    val[29] = t43
    val[30] = t23
    val[31] = t33
    val[32] = t39
    val[33] = t42
    val[34] = t43
    val[35] = t10*t19**2
    val[36] = t12
    val[37] = t26
    val[38] = t45
    val[39] = t35
    val[40] = t46
    val[41] = t31
    val[42] = t12*t49
    val[43] = t12*t47
    val[44] = t12*t48
    val[45] = t26*t49
    val[46] = t26*t47
    val[47] = t26*t48
    val[48] = t45*t49
    val[49] = t45*t47
    val[50] = t45*t48
    val[51] = t35*t49
    val[52] = t35*t47
    val[53] = t35*t48
    val[54] = t46*t49
    val[55] = t46*t47
    val[56] = t46*t48
    val[57] = t31*t49
    val[58] = t31*t47
    val[59] = t31*t48


@numba.njit(cache=True)
def point_moments_tri3_tri6_pieces_val(q, pmap, val):
    """Increments of Me (3 x 3), De (3), Q (3 x 6) of a tri3 slave / tri6 master at one point of a piece pair, w N_i N_k, w N_i, w N_i Nm_l with the parent coordinates c + A xi of both pieces (pmap: cs, As row-major, cm, Am), and their derivatives w.r.t. (xi_s, eta_s, xi_m, eta_m, w). Values only: the derivative output is left out."""
    xi = q[0]
    eta = q[1]
    mxi = q[2]
    meta = q[3]
    w = q[4]
    cs0 = pmap[0]
    cs1 = pmap[1]
    As0 = pmap[2]
    As1 = pmap[3]
    As2 = pmap[4]
    As3 = pmap[5]
    cm0 = pmap[6]
    cm1 = pmap[7]
    Am0 = pmap[8]
    Am1 = pmap[9]
    Am2 = pmap[10]
    Am3 = pmap[11]
    t0 = As0*xi + As1*eta + cs0
    t1 = As2*xi + As3*eta + cs1
    t2 = -t0 - t1 + 1
    t3 = t2*w
    t4 = t0*t3
    t5 = t1*t3
    t6 = t0*w
    t7 = t1*t6
    t8 = t1*w
    t9 = Am0*mxi
    t10 = Am1*meta
    t11 = 2*cm0 + 2*t10 + 2*t9 - 1
    t12 = Am2*mxi
    t13 = Am3*meta
    t14 = 2*cm1 + 2*t12 + 2*t13
    t15 = -t11 - t14
    t16 = cm0 + t10 + t9
    t17 = cm1 + t12 + t13
    t18 = -t16 - t17 + 1
    t19 = t18*t3
    t20 = t16*t3
    t21 = t14 - 1
    t22 = t17*t3
    t23 = 4*cm0 + 4*t10 + 4*t9
    t24 = 4*cm1 + 4*t12 + 4*t13
    t25 = -t23 - t24 + 4
    t26 = t18*t6
    t27 = t16*t6
    t28 = t17*t6
    t29 = t18*t8
    t30 = t16*t8
    t31 = t17*t8
    val[0] = t2**2*w
    val[1] = t4
    val[2] = t5
    val[3] = t4
    val[4] = t0**2*w
    val[5] = t7
    val[6] = t5
    val[7] = t7
    val[8] = t1**2*w
    val[9] = t3
    val[10] = t6
    val[11] = t8
    val[12] = t15*t19
    val[13] = t11*t20
    val[14] = t21*t22
    val[15] = t20*t25
    val[16] = t22*t23
    val[17] = t19*t24
    val[18] = t15*t26
    val[19] = t11*t27
    val[20] = t21*t28
    val[21] = t25*t27
    val[22] = t23*t28
    val[23] = t24*t26
    val[24] = t15*t29
    val[25] = t11*t30
    val[26] = t21*t31
    val[27] = t25*t30
    val[28] = t23*t31
    val[29] = t24*t29


@numba.njit(cache=True, nogil=True)
def pair_moments_tri6_tri6_pieces(xs, xm, nvert, kind, va, vb, gp, gw, need, pmap, val, jac):
    """Moments Me, De, Q of the tri6 slave / tri6 master piece pairs with need[i] (val: (n, 78)) and their derivatives w.r.t. the 18 coordinates of the two tri3 pieces (jac: (n, nv, 18)); pmap (n, 12): the pieces' parent maps; other rows untouched."""
    ks = 3
    km = 3
    nc = 3 * (ks + km)
    nv = 78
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
                    point_moments_tri6_tri6_pieces(q, pmap[i], pv, dpv)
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
                point_moments_tri6_tri6_pieces(q, pmap[i], pv, dpv)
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
def pair_values_tri6_tri6_pieces(xs, xm, nvert, kind, va, vb, gp, gw, skip, pmap, val):
    """Moments Me, De, Q of the tri6 slave / tri6 master piece pairs with skip[i] False (val: (n, 78); other rows untouched), without derivatives."""
    ks = 3
    km = 3
    nv = 78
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
                point_moments_tri6_tri6_pieces_val(q, pmap[i], pv)
                for r in range(nv):
                    val[i, r] += pv[r]



@numba.njit(cache=True, nogil=True)
def pair_moments_tri6_tri3_pieces(xs, xm, nvert, kind, va, vb, gp, gw, need, pmap, val, jac):
    """Moments Me, De, Q of the tri6 slave / tri3 master piece pairs with need[i] (val: (n, 60)) and their derivatives w.r.t. the 18 coordinates of the two tri3 pieces (jac: (n, nv, 18)); pmap (n, 12): the pieces' parent maps; other rows untouched."""
    ks = 3
    km = 3
    nc = 3 * (ks + km)
    nv = 60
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
                    point_moments_tri6_tri3_pieces(q, pmap[i], pv, dpv)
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
                point_moments_tri6_tri3_pieces(q, pmap[i], pv, dpv)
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
def pair_values_tri6_tri3_pieces(xs, xm, nvert, kind, va, vb, gp, gw, skip, pmap, val):
    """Moments Me, De, Q of the tri6 slave / tri3 master piece pairs with skip[i] False (val: (n, 60); other rows untouched), without derivatives."""
    ks = 3
    km = 3
    nv = 60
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
                point_moments_tri6_tri3_pieces_val(q, pmap[i], pv)
                for r in range(nv):
                    val[i, r] += pv[r]



@numba.njit(cache=True, nogil=True)
def pair_moments_tri3_tri6_pieces(xs, xm, nvert, kind, va, vb, gp, gw, need, pmap, val, jac):
    """Moments Me, De, Q of the tri3 slave / tri6 master piece pairs with need[i] (val: (n, 30)) and their derivatives w.r.t. the 18 coordinates of the two tri3 pieces (jac: (n, nv, 18)); pmap (n, 12): the pieces' parent maps; other rows untouched."""
    ks = 3
    km = 3
    nc = 3 * (ks + km)
    nv = 30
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
                    point_moments_tri3_tri6_pieces(q, pmap[i], pv, dpv)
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
                point_moments_tri3_tri6_pieces(q, pmap[i], pv, dpv)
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
def pair_values_tri3_tri6_pieces(xs, xm, nvert, kind, va, vb, gp, gw, skip, pmap, val):
    """Moments Me, De, Q of the tri3 slave / tri6 master piece pairs with skip[i] False (val: (n, 30); other rows untouched), without derivatives."""
    ks = 3
    km = 3
    nv = 30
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
                point_moments_tri3_tri6_pieces_val(q, pmap[i], pv)
                for r in range(nv):
                    val[i, r] += pv[r]

