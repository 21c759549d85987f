# Two entries of data/actuator-catalogue.yaml (values verbatim) for the catalogue CLI tests.
schema_version: 1
catalogue: cdprsim-cli-test

motors:
  - id: maxon-EC45flat-70W-24V-397172
    manufacturer: maxon
    model: "EC 45 flat Ø42.8 mm, brushless, 70 Watt, with Hall sensors"
    order_number: "397172"
    motor_type: brushless_ec
    assigned_power_W: 70
    nominal_voltage_V: 24
    no_load_speed_rpm: 6110
    no_load_current_mA: 234
    nominal_speed_rpm: 4860
    nominal_torque_mNm: 128
    nominal_current_A: 3.21
    stall_torque_mNm: 1460
    stall_current_A: 39.5
    max_efficiency_pct: 85
    terminal_inductance_mH: 0.463
    torque_constant_mNm_per_A: 36.9
    speed_constant_rpm_per_V: 259
    speed_torque_gradient_rpm_per_mNm: 4.26
    mechanical_time_constant_ms: 8.07
    rotor_inertia_gcm2: 181
    thermal_resistance_housing_ambient_K_per_W: 3.56
    thermal_resistance_winding_housing_K_per_W: 4.1
    thermal_time_constant_winding_s: 29.6
    thermal_time_constant_motor_s: 178
    max_winding_temperature_degC: 125
    max_speed_rpm: 10000
    pole_pairs: 8
    phases: 3
    mass_g: 140
    ambient_temperature_range_degC: "-40...+100"
    price_EUR_1to4: 116.73
    compatible_gearheads: [maxon-GP42C-15-203116]
    source:
      url: "https://www.maxongroup.com/maxon/view/product/motor/ecmotor/ecflat/ecflat45/397172"
      edition: "maxon online product page; links catalogue page (english) Version 2019"
      archived_copy: "github.com/ekrimsk/maxon_data motors/motor_0085.html @ 7489aecf94bf (saved 2019-09)"
    confidence: datasheet-text
    checks:
      kn_x_kt_over_30000_per_pi: 1.0008
      stall_torque_kt_U_over_R_mNm: 1457   # catalogue 1460: +0.2 %
      no_load_speed_kn_U_minus_I0R_rpm: 6179   # catalogue 6110: -1.1 %
      flag: false

gearheads:
  - id: maxon-GP42C-15-203116
    manufacturer: maxon
    model: "Planetary Gearhead GP 42 C Ø42 mm, 3 - 15 Nm, Ceramic Version"
    version: "Ceramic version"
    order_number: "203116"
    gearhead_type: planetary
    reduction: "15 : 1"
    ratio_nominal: 15
    reduction_absolute: "91/6"
    ratio_exact: 15.1667   # computed here from reduction_absolute
    stages: 2
    max_continuous_torque_Nm: 7.5
    max_intermittent_torque_Nm: 11.3
    max_efficiency_pct: 81
    mass_inertia_gcm2: 15
    average_backlash_no_load_deg: 0.8
    max_continuous_input_speed_rpm: 8000
    max_intermittent_input_speed_rpm: 8000
    max_motor_shaft_diameter_mm: 10
    max_transmittable_power_continuous_W: 420
    max_transmittable_power_intermittent_W: 630
    gearhead_length_L1_mm: 55.5
    mass_g: 360
    direction_drive_to_output: "="
    price_EUR_1to4: 241.36
    compatible_motors: [maxon-EC45flat-70W-24V-397172]
    source:
      url: "https://www.maxongroup.com/maxon/view/product/gear/planetary/gp42/203116"
      edition: "maxon online product page; links catalogue page (english) Version 2020"
      archived_copy: "github.com/ekrimsk/maxon_data gears/gear_0425.html @ b1fe507faf69 (saved 2020-07)"
    confidence: datasheet-text
