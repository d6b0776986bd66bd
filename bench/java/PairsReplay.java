/*
 * The DAIDALUS Java side of bench/bands.py's replay row: the same pairs CSV, the same work per pair as
 * `python -m pipeline.replay.cli daa PAIRS --bands kinematic` (alert level, each level's conflict
 * interval, time to the corrective volume, the four last times to manoeuvre, the four kinematic band
 * dimensions with their regions, both resolutions, the preferred direction and the recovery information),
 * written as one CSV of records (alert, band, res; the format of tests/data/daidalus_sum_dev and of
 * pipeline.studies.sum_agreement.mismatches, with the alert's conflict intervals and the recovery
 * information as extra columns), so none of the work can be skipped by the JIT.
 *
 *     javac -cp DAIDALUSv2.0.4.jar -d CLASSES PairsReplay.java
 *     java -cp DAIDALUSv2.0.4.jar:CLASSES PairsReplay CONF PAIRS.csv OUT.csv
 *
 * Columns of PAIRS.csv: encounter_id, gen_mode, own x / y (nmi), altitude (ft), track (deg), ground speed
 * (kt), vertical speed (fpm), the same six for the intruder, the intruder's alerter index (the seed
 * columns after it are ignored).  Each pair is its own ownship id, so no hysteresis carries over.
 */

import gov.nasa.larcfm.ACCoRD.BandsRegion;
import gov.nasa.larcfm.ACCoRD.ConflictData;
import gov.nasa.larcfm.ACCoRD.Daidalus;
import gov.nasa.larcfm.ACCoRD.RecoveryInformation;
import gov.nasa.larcfm.Util.Interval;
import gov.nasa.larcfm.Util.Position;
import gov.nasa.larcfm.Util.Velocity;

import java.io.BufferedReader;
import java.io.FileReader;
import java.io.IOException;
import java.io.PrintWriter;

public class PairsReplay {

    static final String[] DIMS = {"hdir", "hs", "vs", "alt"};
    static final String[] UNITS = {"deg", "knot", "fpm", "ft"};

    static int length(Daidalus d, int k) {
        switch (k) {
            case 0: return d.horizontalDirectionBandsLength();
            case 1: return d.horizontalSpeedBandsLength();
            case 2: return d.verticalSpeedBandsLength();
            default: return d.altitudeBandsLength();
        }
    }

    static Interval interval(Daidalus d, int k, int i) {
        switch (k) {
            case 0: return d.horizontalDirectionIntervalAt(i, UNITS[k]);
            case 1: return d.horizontalSpeedIntervalAt(i, UNITS[k]);
            case 2: return d.verticalSpeedIntervalAt(i, UNITS[k]);
            default: return d.altitudeIntervalAt(i, UNITS[k]);
        }
    }

    static BandsRegion region(Daidalus d, int k, int i) {
        switch (k) {
            case 0: return d.horizontalDirectionRegionAt(i);
            case 1: return d.horizontalSpeedRegionAt(i);
            case 2: return d.verticalSpeedRegionAt(i);
            default: return d.altitudeRegionAt(i);
        }
    }

    static double resolution(Daidalus d, int k, boolean up) {
        switch (k) {
            case 0: return d.horizontalDirectionResolution(up, UNITS[k]);
            case 1: return d.horizontalSpeedResolution(up, UNITS[k]);
            case 2: return d.verticalSpeedResolution(up, UNITS[k]);
            default: return d.altitudeResolution(up, UNITS[k]);
        }
    }

    static boolean preferred(Daidalus d, int k) {
        switch (k) {
            case 0: return d.preferredHorizontalDirectionRightOrLeft();
            case 1: return d.preferredHorizontalSpeedUpOrDown();
            case 2: return d.preferredVerticalSpeedUpOrDown();
            default: return d.preferredAltitudeUpOrDown();
        }
    }

    static RecoveryInformation recovery(Daidalus d, int k) {
        switch (k) {
            case 0: return d.horizontalDirectionRecoveryInformation();
            case 1: return d.horizontalSpeedRecoveryInformation();
            case 2: return d.verticalSpeedRecoveryInformation();
            default: return d.altitudeRecoveryInformation();
        }
    }

    static double lastTime(Daidalus d, int k) {
        switch (k) {
            case 0: return d.lastTimeToHorizontalDirectionManeuver(1);
            case 1: return d.lastTimeToHorizontalSpeedManeuver(1);
            case 2: return d.lastTimeToVerticalSpeedManeuver(1);
            default: return d.lastTimeToAltitudeManeuver(1);
        }
    }

    /** Six decimals, and inf / -inf / nan as the project's tables write them. */
    static String num(double x) {
        if (Double.isNaN(x)) return "nan";
        if (Double.isInfinite(x)) return x > 0 ? "inf" : "-inf";
        return String.format("%.6f", x);
    }

    public static void main(String[] args) throws IOException {
        Daidalus daa = new Daidalus();
        if (!daa.loadFromFile(args[0])) {
            System.err.println("cannot read the configuration " + args[0]);
            System.exit(2);
        }
        try (BufferedReader in = new BufferedReader(new FileReader(args[1]));
                PrintWriter out = new PrintWriter(args[2])) {
            in.readLine();
            out.println("record,case_id,alert_level,dimension,units,index,low,up,region,preferred_up_or_right,"
                    + "resolution_up_or_right,resolution_down_or_left,last_time_to_maneuver_s,"
                    + "L1_time_in_s,L1_time_out_s,L2_time_in_s,L2_time_out_s,L3_time_in_s,L3_time_out_s,"
                    + "time_to_corrective_volume_s,recovery_computed,recovery_saturated,time_to_recovery_s,"
                    + "recovery_n_factor");
            String line;
            while ((line = in.readLine()) != null) {
                if (line.isEmpty()) continue;
                String[] f = line.split(",");
                double[] v = new double[12];
                for (int i = 0; i < 12; i++) v[i] = Double.parseDouble(f[2 + i]);
                String id = f[0];
                daa.setOwnshipState(id, Position.makeXYZ(v[0], "nmi", v[1], "nmi", v[2], "ft"),
                        Velocity.makeTrkGsVs(v[3], "deg", v[4], "knot", v[5], "fpm"), 0.0);
                int ac = daa.addTrafficState("Intruder", Position.makeXYZ(v[6], "nmi", v[7], "nmi", v[8], "ft"),
                        Velocity.makeTrkGsVs(v[9], "deg", v[10], "knot", v[11], "fpm"));
                daa.setAlerterIndex(ac, Integer.parseInt(f[14]));
                StringBuilder a = new StringBuilder("alert,").append(id).append(',').append(daa.alertLevel(ac));
                a.append(",,,,,,,,,,");
                for (int level = 1; level <= 3; level++) {
                    ConflictData c = daa.violationOfAlertThresholds(ac, level);
                    a.append(',').append(num(c.getTimeIn())).append(',').append(num(c.getTimeOut()));
                }
                a.append(',').append(num(daa.timeToCorrectiveVolume(ac))).append(",,,,");
                out.println(a);
                for (int k = 0; k < 4; k++) {
                    for (int i = 0; i < length(daa, k); i++) {
                        Interval b = interval(daa, k, i);
                        out.println("band," + id + ",," + DIMS[k] + "," + UNITS[k] + "," + i + "," + num(b.low) + ","
                                + num(b.up) + "," + region(daa, k, i) + ",,,,,,,,,,,,,,,");
                    }
                    RecoveryInformation r = recovery(daa, k);
                    out.println("res," + id + ",," + DIMS[k] + "," + UNITS[k] + ",,,,," + (preferred(daa, k) ? 1 : 0)
                            + "," + num(resolution(daa, k, true)) + "," + num(resolution(daa, k, false)) + ","
                            + num(lastTime(daa, k)) + ",,,,,,,," + (r.recoveryBandsComputed() ? 1 : 0) + ","
                            + (r.recoveryBandsSaturated() ? 1 : 0) + "," + num(r.timeToRecovery()) + "," + r.nFactor());
                }
            }
        }
    }
}
