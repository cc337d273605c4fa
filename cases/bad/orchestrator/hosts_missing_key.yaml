# expect: ssh key '.*/no-such-asperity-key' of host 'far' does not exist
# A run across hosts: a login key that is not there
name: elastic_tube
description: 1D elastic tube, strongly coupled
parameters:
  cells: 100
  length: 10
  E: 10000
  u0: 10
  amplitude: 3
  frequency: 5
time: {end: 1.0}
coupling:
  participants: [fluid, solid]
  scheme: serial-implicit
  first: fluid
  window: 0.01
  max_iterations: 40
  meshes:
    - {name: tube, owner: solid, dim: 1}
  data:
    - {name: pressure, mesh: tube, from: fluid, to: [solid]}
    - {name: area, mesh: tube, from: solid, to: [fluid]}
  convergence:
    - {data: pressure, relative: 1.0e-5}
    - {data: area, relative: 1.0e-5}
  acceleration: {type: iqn-ils, initial_relaxation: 0.1, reuse: 8, filter: 1.0e-4}
participants:
  fluid: {executable: tube_participant}
  solid: {executable: tube_participant, host: far}
hosts:
  hosts:
    - {name: here, address: 127.0.0.1}
    - {name: far, address: 198.51.100.7, ssh: {key: ~/no-such-asperity-key}}
