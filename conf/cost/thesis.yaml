# Resolution cost of the thesis (chapter 4, docs/models.md A7): cost = W_rank F_rank + W_ht F_ht + W_wcs F_wcs.
#   F_rank: rank of the manoeuvre type (after NASA GRACE); the thesis gives no rank for the altitude
#           manoeuvre: ours flies it with a vertical-speed change, so it takes the vertical-speed ranks.
#   F_ht:   (T_end - T_start) / T_lookahead, T_start = manoeuvre start, T_end = start of the return.
#   F_wcs:  sum over the re-simulated steps of WCS x w, w = 1 except LoWC where w = T_end - T_start.
defaults:
  - schema_cost
  - _self_

name: thesis
w_rank: 0.1
w_ht: 0.5
w_wcs: 1.0
lookahead_s: 180.0     # T_lookahead (the thesis does not print it; DAIDALUS' lookahead)
conflict_wcs: 4        # a resolution still conflicts when it loses DAA well clear (WCS 4)
wcs_from: manoeuvre    # F_wcs counted from the manoeuvre start (manoeuvre) or from the first alert (alert)
wcs_until: end         # ... to the end of the re-simulated flight (end) or to the start of the return (return)
rank:
  track_right: 0
  track_left: 1
  vs_up: 2
  vs_down: 3
  gs_down: 4
  gs_up: 5
  alt_up: 2
  alt_down: 3
  tcas_ra: 2
published:             # thesis Tables 5, 7, 9, 11, 13 (docs/models.md A9)
  case1: {altitude: 8.70976, track: 8.41112, vertical_speed: 8.61112, ground_speed: 8.56538e5}
  case2: {altitude: 8.6223, track: 8.4250, vertical_speed: 8.6112, ground_speed: 8.6223}
  case3: {altitude: 8.6333, track: 8.4334, vertical_speed: 8.6333, ground_speed: 9.0250}
  case4: {altitude: 61.6333, track: 8.4362, vertical_speed: 9.0277, ground_speed: 8.6333}
  case5: {altitude: 8.6333, track: 8.4361, vertical_speed: 8.6333, ground_speed: 9.0277}
