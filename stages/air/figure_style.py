"""The colours and names the air figures share: Well Clear Score levels 0..4 (None to LoWC), band
regions, and the resolution candidates in the order drawn."""

SCORE_NAMES = ["None", "Preventive", "Corrective", "Warning", "LoWC"]
SCORE_COLOURS = ["#bbbbbb", "#f2c744", "#f08c2b", "#d7301f", "#7a0177"]
REGION_COLOURS = {
    "NONE": "#cfe8cf",
    "FAR": "#f7e27a",
    "MID": "#f2a93b",
    "NEAR": "#d7301f",
    "RECOVERY": "#2ca25f",
    "UNKNOWN": "#999999",
}
RES_COLOURS = ["#1f77b4", "#2ca02c", "#9467bd", "#8c564b", "#e377c2", "#17becf", "#bcbd22", "#ff7f0e"]
