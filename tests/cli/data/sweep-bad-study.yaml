schema_version: 1
base: cpr-a
parameters:
  model.carrier.mass: [18.0, 22.0]
  controller.kpp: [300, 500]
metrics: [carrier_error_max]
