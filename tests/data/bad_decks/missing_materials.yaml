# expect: key 'materials': missing required key
title: bad deck corpus base
mesh:
  blocks:
    height: 0.1
    ny: 1
    stack:
      - {name: a, region: gas, length: 1.0, nx: 10}
      - {name: b, region: solid, length: 1.0, nx: 10}
regions:
  gas: {material: air, rho: 1.0, p: 1.0}
  solid: {material: steel, rho: 7.9, p: 0.0}
boundaries:
  - {nodes: xmin, type: symmetry}
gauges:
  - {name: g1, x: 0.5, y: 0.0}
time:
  end: 0.1
output:
  snapshot_times: [0.05]
