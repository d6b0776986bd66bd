# Boeing 787-8, performance envelope from OpenAP (null = take OpenAP's value).
defaults:
  - schema_aircraft
  - _self_

name: b788
openap_type: b788
max_bank_deg: 25.0        # airliner bank limit (not in OpenAP)
max_accel_mps2: 0.5       # longitudinal acceleration limit (not in OpenAP)
v_min_kt: null            # TAS; OpenAP: CAS of the minimum final-approach speed, converted at altitude
v_max_kt: null            # TAS; OpenAP: min(VMO, MMO) converted at altitude
max_climb_fpm: null       # OpenAP WRAP climb_vs_concas maximum
max_descent_fpm: null     # OpenAP WRAP descent_vs_concas minimum (magnitude)
ceiling_ft: null          # OpenAP ceiling
