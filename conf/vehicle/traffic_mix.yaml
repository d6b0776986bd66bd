# The traffic kind's aircraft: one OpenAP type drawn per flight (ground speeds clipped into its envelope).
defaults:
  - schema_traffic_mix
  - _self_

name: traffic_mix
types: [a320, b738, b788]
max_bank_deg: 25.0     # flight-plan traffic (scenario=traffic_flights): turns and speed changes of every flight
max_accel_mps2: 0.5
