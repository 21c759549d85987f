# A study whose second variant is a silly run (docs/sweep.md sec. 3): a sweep asks nothing, so
# that variant's row is refused with its estimate, and the others run.
schema_version: 1
name: cli-huge-duration
base: cpr-a
parameters:
  duration: [3.5, 1.0e9]   # [s]
metrics: [carrier_error_max]
