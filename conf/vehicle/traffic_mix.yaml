# The traffic kind's aircraft: one OpenAP type drawn per flight (ground speeds clipped into its envelope).
defaults:
  - schema_traffic_mix
  - _self_

name: traffic_mix
types: [a320, b738, b788]
