# A CWU study whose second variant takes an RK4 step of 1e-12 s: refused with its estimate.
schema_version: 1
name: cli-cwu-tiny-step
base: constant-drum
parameters:
  integrator.step: [1.0e-4, 1.0e-12]   # [s]
metrics: [theta_total]
