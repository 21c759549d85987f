# A parameter study on a CWU base for the CLI tests (docs/sweep.md sec. 1.1): load mass x kp on
# the seed's CWUSOFT winch case; the base's kind is told by its built-in name.
schema_version: 1
name: cli-cwu-mass-kp
base: seed-two-cylinder
parameters:
  load.mass: [0.064, 0.2]      # [kg]
  controller.kp: [50, 100]     # [V/rad]
metrics: [theta_total, load_error_max, voltage_max, limits.torque_limit.peak_ratio]
keep: [1]
