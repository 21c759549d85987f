# A workspace base the workspace command refuses (a 1-point grid): exit 2 at the base key.
schema_version: 1
base: {workspace: cpr-a, resolution: 1}
parameters:
  model.carrier.mass: [10, 40]
metrics: [fraction.static]
