# Return to the route after a resolution (docs/models.md A6).
defaults:
  - schema_recover
  - _self_

step_s: 5.0          # return-time search step around the CPA
max_steps: 24        # search bound in each direction
rejoin_ahead_s: 60.0 # the rejoin waypoint is the route position this long after the return starts
hold: until_return   # until_return: search around the CPA, earlier while conflict-free; until_clear: not before the CPA
