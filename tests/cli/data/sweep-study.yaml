# A small parameter study for the CLI tests (docs/sweep.md): carrier mass x kp on the paper case.
schema_version: 1
name: cli-mass-kp
base: cpr-a
parameters:
  model.carrier.mass: [18.0, 22.0]
  controller.kp: {range: [300, 500], count: 2}
metrics: [carrier_error_max, tension_min]
keep: [3]
