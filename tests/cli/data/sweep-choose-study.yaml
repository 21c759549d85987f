# A parameter study on a choose base for the CLI tests (docs/sweep.md sec. 1.1): the heavier
# payload x the carrier speed of a small task; the base's kind is told by its file's keys.
schema_version: 1
name: cli-choose-payload-speed
base: sweep-choose-task.yaml
parameters:
  payload_mass[1]: [15, 40]    # [kg]
  v_max: [0.2, 0.417]          # [m/s]
metrics:
  - chosen
  - feasible
  - ranking[0].feasible_fraction
  - ranking[0].gearbox
keep: [1]
