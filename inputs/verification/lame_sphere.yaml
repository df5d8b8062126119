# Lame: a thick-walled sphere (inner radius a = 0.5 cm, outer b = 1.0 cm) under internal pressure,
# in rz on a quarter annulus (x = z along the axis, y = r; theta_min the axis, theta_max the plane
# z = 0). An elastic solid (Mie-Grueneisen with s = 0, Gamma0 = 0: bulk modulus K = rho0 c0^2 =
# 0.675 Mbar; G = 0.25 Mbar); the pressure ramps up over 20 us (~25 wave transits of the wall) and
# holds. Exact (quasi-static, small strain): u(r) = A r + B / r^2, A = p a^3 / (3K (b^3 - a^3)),
# B = p a^3 b^3 / (4G (b^3 - a^3)). With Y0 = 1e-3 Mbar and p = 1.19634e-3 Mbar (set by the test),
# elastic-perfectly plastic: the plastic zone reaches c = 0.75 cm, from
# p = 2 Y ln(c / a) + (2 Y / 3)(1 - c^3 / b^3) (Hill). The test computes both.
title: lame_sphere
geometry: rz
mesh:
  polar: {r_inner: 0.5, radius: 1.0, nr: 20, ntheta: 30, angle: 90, region: wall}
materials:
  solid:
    eos: {mie_gruneisen: {rho0: 2.7, c0: 0.5, s: 0.0, gamma0: 1.0e-6}}
    strength: {shear_modulus: 0.25, yield: {constant: {Y0: 0.01}}}
regions:
  wall: {material: solid, rho: 2.7, p: 0.0}
boundaries:
  - {nodes: theta_max, type: symmetry}
  - {nodes: inner, type: pressure, p: 1.0e-4, ramp: 20.0}
gauges:
  - {name: inner_axis, x: 0.5, y: 0.0}
  - {name: outer_45, x: 0.7071, y: 0.7071}
time: {end: 30.0}
analysis: {plateau_delay: 0.5, plateau_window: 2.0}
