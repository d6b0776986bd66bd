# The ownship of scenario=safety_uncor flown along recorded trajectories (scenario/ownship=trajectory):
# segments cut from a trajectory set in em-pairing-uncor-importancesampling's format, as its
# sampleTrajectory.m cuts them (models.air.safety.trajectory_tracks).  Shipped: em_pairing_example, the
# tool's 100 Example_Trajectory_Encounters (X11, encounter_models/LICENSE-em-pairing); your own set:
# scenario.ownship.trajectories=/path/to/folder (metadata.csv + one CSV per trajectory, 1 Hz).
name: trajectory
model: null
trajectories: em_pairing_example
sample_by_duration: false   # sampleByDurationOwnship = 0 in the tool's example INI files
altitude_layers_ft: null
turn_rate_deg_s: null
vertical_accel_g: null
horizontal_accel_mps2: null
max_climb_fpm: null
max_descent_fpm: null
max_bank_deg: null
min_speed_kt: 5.0        # the example set's slowest trajectory flies 6.1 kt (the uncorrelated model's 0-30 kt bin): below track_limits' 30
max_speed_kt: null
