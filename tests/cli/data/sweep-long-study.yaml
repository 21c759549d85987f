# 40 runs of the paper case: long enough to be interrupted mid-way (check_sweep_interrupt.sh).
schema_version: 1
name: cli-long
base: cpr-a
parameters:
  model.carrier.mass: {range: [18, 22], count: 8}
  controller.kp: {range: [300, 500], count: 5}
metrics: [carrier_error_max]
