# A parameter study on a workspace base for the CLI tests (docs/sweep.md sec. 1.1): the carrier
# mass x the task speed of CPR-A's actuator workspace on the maxon drives of cpr-a-maxon.
schema_version: 1
name: cli-workspace-mass-speed
base: {workspace: cpr-a, scenario: cpr-a-maxon, resolution: 4, v_max: 0.2}
parameters:
  model.carrier.mass: [10, 40]    # [kg]
  v_max: [0.1, 0.5]               # [m/s]
metrics: [fraction.actuator, fraction.static, volume_m3.actuator, inscribed_box.volume_m3]
keep: [3]
