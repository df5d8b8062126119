# Figs. 5e, 5f: elastic-plastic grains with linear hardening, the paper's two fits (G 0.1 Mbar;
# "flow strength" 0.004 / 0.005 Mbar, "yield strength" 0.005 / 0.01 Mbar). The paper does not define
# them; crush maps them two ways (docs/validation.md "The sugar mesoscale case"): (A, the default) flow strength = the
# initial yield Y0, yield strength = the hardening modulus H (Y = Y0 + H eps_p); (B) flow strength =
# Y0 and yield strength = the cap Y_max that hardening saturates at, with H = 0.1 Mbar (= G, fast
# hardening). One packing (seed 1; EPP, Table II, is the yield sweep's 1.1e-3 point).
base: ../sugar_mesoscale.yaml
set: {time.end: "9.5", output.snapshot_times: "[9.5]"}   # the transmitted plateau window ends by ~9 us
ensemble: {key: mesh.layers.stack.sugar.packing.seed, seeds: [1]}
gauges: [input_line, transmitted_line]
sweeps:
  - name: hardening
    cases:
      - {label: "Fit 1 (A): Y0 0.004, H 0.005", set: {materials.sugar_grain.strength.yield: "{linear_hardening: {Y0: 0.004, H: 0.005}}"}}
      - {label: "Fit 2 (A): Y0 0.005, H 0.01", set: {materials.sugar_grain.strength.yield: "{linear_hardening: {Y0: 0.005, H: 0.01}}"}}
      - {label: "Fit 1 (B): Y0 0.004, Ymax 0.005", set: {materials.sugar_grain.strength.yield: "{linear_hardening: {Y0: 0.004, H: 0.1, Y_max: 0.005}}"}}
      - {label: "Fit 2 (B): Y0 0.005, Ymax 0.01", set: {materials.sugar_grain.strength.yield: "{linear_hardening: {Y0: 0.005, H: 0.1, Y_max: 0.01}}"}}
