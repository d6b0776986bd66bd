# TCAS II v7.1 as a vertical-only resolver.  Thresholds: thesis Table 2 (thesis chapter 3.1) as NASA
# DAIDALUS v2.0.4 TCASTable / TCAS3D.conf encodes them: a level holds up to and including alt_max_ft
# (SL 1 is below 0 ft, SL 8 above 42000 ft, with the same tau/DMOD as SL 7); TCOA = TAU.
# RA selection (sense, strength, strengthening, reversal) is this project's model of the v7.1 logic
# (FAA "Introduction to TCAS II Version 7.1", 2011); its rates and pilot delays are below.
# Composed into every air run for Tables 2 and 3; solver=tcas2 flies its RAs (composed into solver).
lookahead_s: 60.0
hmd_filter: true
levels:
  #  sl  alt_max_ft  TA: tau_s dmod_nmi zthr_ft   RA: tau_s dmod_nmi zthr_ft alim_ft hmd_ft
  - {sl: 1, alt_max_ft: 0,     tau_ta_s: 0,  dmod_ta_nmi: 0.0,  zthr_ta_ft: 0,    tau_ra_s: 0,  dmod_ra_nmi: 0.0,  zthr_ra_ft: 0,   alim_ft: 0,   hmd_ra_ft: 0}
  - {sl: 2, alt_max_ft: 1000,  tau_ta_s: 20, dmod_ta_nmi: 0.30, zthr_ta_ft: 850,  tau_ra_s: 0,  dmod_ra_nmi: 0.0,  zthr_ra_ft: 0,   alim_ft: 0,   hmd_ra_ft: 0}
  - {sl: 3, alt_max_ft: 2350,  tau_ta_s: 25, dmod_ta_nmi: 0.33, zthr_ta_ft: 850,  tau_ra_s: 15, dmod_ra_nmi: 0.20, zthr_ra_ft: 600, alim_ft: 300, hmd_ra_ft: 1215}
  - {sl: 4, alt_max_ft: 5000,  tau_ta_s: 30, dmod_ta_nmi: 0.48, zthr_ta_ft: 850,  tau_ra_s: 20, dmod_ra_nmi: 0.35, zthr_ra_ft: 600, alim_ft: 300, hmd_ra_ft: 2126}
  - {sl: 5, alt_max_ft: 10000, tau_ta_s: 40, dmod_ta_nmi: 0.75, zthr_ta_ft: 850,  tau_ra_s: 25, dmod_ra_nmi: 0.55, zthr_ra_ft: 600, alim_ft: 350, hmd_ra_ft: 3342}
  - {sl: 6, alt_max_ft: 20000, tau_ta_s: 45, dmod_ta_nmi: 1.00, zthr_ta_ft: 850,  tau_ra_s: 30, dmod_ra_nmi: 0.80, zthr_ra_ft: 600, alim_ft: 400, hmd_ra_ft: 4861}
  - {sl: 7, alt_max_ft: 42000, tau_ta_s: 48, dmod_ta_nmi: 1.30, zthr_ta_ft: 850,  tau_ra_s: 35, dmod_ra_nmi: 1.10, zthr_ra_ft: 700, alim_ft: 600, hmd_ra_ft: 6683}
  - {sl: 8, alt_max_ft: .inf,  tau_ta_s: 48, dmod_ta_nmi: 1.30, zthr_ta_ft: 1200, tau_ra_s: 35, dmod_ra_nmi: 1.10, zthr_ra_ft: 800, alim_ft: 700, hmd_ra_ft: 6683}
ra:
  rate_fpm: 1500              # initial climb / descend RA
  increase_rate_fpm: 2500     # strengthened (increase) RA
  limits_fpm: [2000, 1000, 500, 0]   # preventive vertical-speed limits, weakest first (thesis Table 3)
  delay_initial_s: 5.0        # pilot response to the first RA (docs/models.md A4)
  delay_change_s: 2.5         # to a strengthening or reversal
  accel_initial_g: 0.25
  accel_change_g: 0.35
  descend_inhibit_ft: 1100    # no descend RA below this altitude
  table3_climb_max_fpm: 2000     # thesis Table 3: climb / descend RAs require 1500 to 2000 fpm (table only)
  table3_maintain_max_fpm: 4400  # thesis Table 3: maintain RAs 1500 to 4400 fpm (table only)
  max_reversals: 1
