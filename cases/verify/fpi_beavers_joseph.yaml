# Beavers and Joseph's experiment (1967): steady pressure-driven flow in a channel of height H
# over a rigid porous bed of permeability K (issue 22, verification 2). The bed's top, the fpi
# interface, lies off the fluid grid's lines (y = d); the channel's top wall is no-slip; both ends
# carry the pressure of a uniform gradient G (the fluid: normal traction, tangential velocity
# zero; the bed: its fluid pressure), so the flow is fully developed. In the bed Darcy's law
# gives the seepage Q = K G / mu; in the channel -mu u'' = G with u(H) = 0 and the
# Beavers-Joseph condition eq:fpi_bj, kappa mu u'(0) = u(0) - Q, kappa = sqrt(K) / (alpha mu):
#   u(y') = G / (2 mu) (-y'^2 + A y' + B),  A = s (B - 2 K),  B = (H^2 + 2 s H K) / (1 + s H),
#   s = alpha / sqrt(K),  y' = y - d.
# The metrics compare the slip velocity and the profile at five heights with this.
name: fpi_beavers_joseph
description: channel flow over a porous bed, Beavers-Joseph slip against the closed form
parameters:
  G: 1.0
  mu: 1.0
  K: 1.0e-3
  alpha: 1.0
  H: 1.0
  d: 0.52
  saffman: 0
  s: alpha/sqrt(K)
  B: (H^2 + 2*s*H*K*(1 - saffman))/(1 + s*H)
  A: s*(B - 2*K*(1 - saffman))
time: {mode: steady, end: 1, step: 1}
bodies:
  - name: fluid
    type: fluid
    grid: {origin: [0, 0], size: [1, d + H], cells: [16, 24]}
    fluid: {viscosity: mu, density: 1}
    boundary_conditions:
      - {side: left, type: traction, components: normal, value: ["G*1", 0]}
      - {side: right, type: traction, components: normal, value: [0, 0]}
      - {side: top, type: velocity}
  - name: bed
    type: poro
    mesh: {rectangle: {origin: [0, 0], size: [1, d]}, cells: [16, 8]}
    material:
      E: 1.0e12
      nu: 0.0
      c_tilde: 0
      alpha: 2
      kappa: 1.0e12
      eta: 1.0e3
      porosity: 0.5
      permeability: K
      permeability_model: constant
    fluid: {viscosity: mu, density: 1}
    boundary_conditions:
      - {boundary: outline, type: displacement, value: [0, 0]}
      - {boundary: bottom, type: fluid_velocity, components: normal, value: [0]}
      - {boundary: left, type: fluid_pressure, value: ["G*1"]}
      - {boundary: right, type: fluid_pressure, value: [0]}
    sections: [{name: mid, from: [0.5, 0], to: [0.5, d]}]
interfaces:
  - {name: bed_top, type: fpi, between: [fluid.bed, bed.outline], alpha_bj: alpha}
monitors:
  - {name: seepage_flux, type: leak_rate, body: bed, section: mid}
  - {name: u_slip, type: point, body: fluid, quantity: velocity, component: x, point: [0.5, d]}
  - {name: u_q1, type: point, body: fluid, quantity: velocity, component: x, point: [0.5, d + 0.25*H]}
  - {name: u_q2, type: point, body: fluid, quantity: velocity, component: x, point: [0.5, d + 0.5*H]}
  - {name: u_q3, type: point, body: fluid, quantity: velocity, component: x, point: [0.5, d + 0.75*H]}
metrics:
  - {name: slip_rel_error, type: relative_error, of: u_slip, reference: G/(2*mu)*B}
  - {name: q1_rel_error, type: relative_error, of: u_q1, reference: "G/(2*mu)*(-(0.25*H)^2 + A*0.25*H + B)"}
  - {name: q2_rel_error, type: relative_error, of: u_q2, reference: "G/(2*mu)*(-(0.5*H)^2 + A*0.5*H + B)"}
  - {name: q3_rel_error, type: relative_error, of: u_q3, reference: "G/(2*mu)*(-(0.75*H)^2 + A*0.75*H + B)"}
  - {name: seepage_rel_error, type: relative_error, of: seepage_flux, reference: K*G/mu*d}
coupling:
  participants: [fluid, bed]
  scheme: serial-implicit
  first: fluid
  window: 1
  max_iterations: 60
  meshes:
    - {name: bed_outline, owner: bed, interface: bed_top}
  data:
    - {name: bed_displacement, mesh: bed_outline, components: 2, from: bed, to: [fluid], quantity: displacement}
    - {name: bed_velocity, mesh: bed_outline, components: 2, from: bed, to: [fluid], quantity: velocity}
    - {name: bed_seepage, mesh: bed_outline, components: 2, from: bed, to: [fluid], quantity: seepage}
    - {name: bed_permeability, mesh: bed_outline, components: 1, from: bed, to: [fluid], quantity: permeability}
    - {name: bed_force, mesh: bed_outline, components: 2, from: fluid, to: [bed], quantity: force}
    - {name: bed_fluid_force, mesh: bed_outline, components: 2, from: fluid, to: [bed], quantity: fluid_force}
  convergence:
    - {data: bed_seepage, relative: 1.0e-8}
    - {data: bed_fluid_force, relative: 1.0e-8}
  acceleration: {type: iqn-ils, initial_relaxation: 0.5}
