#!/usr/bin/env python3
"""Independent oracle for shipnav's navigation-solution NMEA output (io/nav_nmea).

Usage: nav_nmea_oracle.py FILE.jsonl

Each line of FILE is {"type": "GGA", "sentence": "$INGGA,...*hh\\r\\n", "expect": {...}, "tol": {...}}: a
sentence emitted by io/nav_nmea and the values of the navigation solution it was made from (not what our own
parser read back), in the units pynmea2 reports (degrees, knots, km/h, seconds of day, metres). pynmea2
(Debian python3-nmea2) parses every sentence with checksum verification; each value must agree with the
solution within the tolerance the test gives (the printed resolution). A null expected value means the field
must be empty. THS, which pynmea2 1.15 does not know, is checked with pynmea2's framing regex and checksum
function. Every sentence must be at most 82 characters including CR LF and use the talker in "talker".
Exit status 0 when everything agrees, 1 otherwise (each disagreement printed).
"""
import json
import sys

import pynmea2

failures = []


def fail(rec, what):
    failures.append(f"{rec['type']}: {what}: {rec['sentence'].strip()}")


def tod(t):
    return t.hour * 3600 + t.minute * 60 + t.second + t.microsecond * 1e-6


def empty(v):
    return v is None or v == ""


def near(rec, name, got, want, tol, wrap=None):
    if want is None:
        if not empty(got):
            fail(rec, f"{name}: pynmea2 {got!r}, expected an empty field")
        return
    if empty(got):
        fail(rec, f"{name}: pynmea2 has no value, expected {want}")
        return
    d = float(got) - float(want)
    if wrap is not None:
        d = (d + wrap / 2) % wrap - wrap / 2
    if abs(d) > tol:
        fail(rec, f"{name}: pynmea2 {float(got)!r} vs solution {want!r} (tolerance {tol})")


def equal(rec, name, got, want):
    if got != want:
        fail(rec, f"{name}: pynmea2 {got!r} vs expected {want!r}")


def near_tod(rec, got, want, tol):
    # pynmea2 truncates the fraction to whole microseconds: 2 us on top of the printed resolution.
    d = (got - want + 43200.0) % 86400.0 - 43200.0
    if abs(d) > tol + 2e-6:
        fail(rec, f"time of day: pynmea2 {got} vs solution {want} (tolerance {tol})")


def check(rec):
    s = rec["sentence"]
    e = rec["expect"]
    tol = rec.get("tol", {})
    t = rec["type"]
    if len(s) > 82 or not s.endswith("\r\n"):
        fail(rec, f"length {len(s)} (max 82 including CR LF) or no CR LF")
    s = s.strip()
    if t == "THS":
        m = pynmea2.NMEASentence.sentence_re.match(s)
        if not m:
            fail(rec, "pynmea2 framing regex does not match")
            return
        body = s[1:s.index("*")]
        if int(s[s.index("*") + 1:], 16) != pynmea2.NMEASentence.checksum(body):
            fail(rec, "checksum")
        fields = body.split(",")
        equal(rec, "address", fields[0], rec["talker"] + "THS")
        equal(rec, "field count", len(fields), 3)
        near(rec, "heading", fields[1] or None, e["heading_deg"], tol.get("deg", 0.0), 360.0)
        equal(rec, "mode", fields[2], e["mode"])
        return
    msg = pynmea2.parse(s, check=True)
    if t == "PASHR":
        equal(rec, "class", type(msg).__name__, "ASHRATT")
    else:
        equal(rec, "talker", msg.talker, rec["talker"])
        equal(rec, "sentence_type", msg.sentence_type, t)
    if t == "GGA":
        near_tod(rec, tod(msg.timestamp), e["tod_s"], tol["tod_s"])
        equal(rec, "gps_qual", msg.gps_qual, e["quality"])
        if e["lat_deg"] is None:
            equal(rec, "lat (empty)", msg.lat, "")
            equal(rec, "lon (empty)", msg.lon, "")
        else:
            near(rec, "latitude", msg.latitude, e["lat_deg"], tol["latlon_deg"])
            near(rec, "longitude", msg.longitude, e["lon_deg"], tol["latlon_deg"], 360.0)
        near(rec, "altitude", msg.altitude, e["alt_m"], tol.get("alt_m", 0.0))
        near(rec, "geo_sep", msg.geo_sep, e["sep_m"], tol.get("alt_m", 0.0))
        near(rec, "num_sats", msg.num_sats, e["sats"], 0)
        near(rec, "horizontal_dil", msg.horizontal_dil, e["hdop"], 0.05 + 1e-9)
    elif t == "RMC":
        near_tod(rec, tod(msg.timestamp), e["tod_s"], tol["tod_s"])
        equal(rec, "status", msg.status, e["status"])
        equal(rec, "mode (field 12)", msg.data[11] if len(msg.data) > 11 else None, e["mode"])
        if e["lat_deg"] is None:
            equal(rec, "lat (empty)", msg.lat, "")
        else:
            near(rec, "latitude", msg.latitude, e["lat_deg"], tol["latlon_deg"])
            near(rec, "longitude", msg.longitude, e["lon_deg"], tol["latlon_deg"], 360.0)
        near(rec, "spd_over_grnd", msg.spd_over_grnd, e["sog_kn"], tol.get("kn", 0.0))
        near(rec, "true_course", msg.true_course, e["cog_deg"], tol.get("deg", 0.0), 360.0)
        d = msg.datestamp
        equal(rec, "datestamp", [d.year, d.month, d.day], e["date"])
    elif t == "VTG":
        near(rec, "true_track", msg.true_track, e["cog_deg"], tol.get("deg", 0.0), 360.0)
        near(rec, "mag_track", msg.mag_track, None, 0.0)
        near(rec, "spd_over_grnd_kts", msg.spd_over_grnd_kts, e["sog_kn"], tol.get("kn", 0.0))
        kmh = None if e["sog_kn"] is None else e["sog_kn"] * 1.852
        near(rec, "spd_over_grnd_kmph", msg.spd_over_grnd_kmph, kmh, tol.get("kmh", 0.0))
        equal(rec, "faa_mode", msg.faa_mode, e["mode"])
    elif t == "ZDA":
        near_tod(rec, tod(msg.timestamp), e["tod_s"], tol["tod_s"])
        equal(rec, "date", [msg.year, msg.month, msg.day], e["date"])
        equal(rec, "local_zone", msg.local_zone, 0)
    elif t == "HDT":
        near(rec, "heading", msg.heading, e["heading_deg"], tol.get("deg", 0.0), 360.0)
        equal(rec, "hdg_true", msg.hdg_true, "T")
    elif t == "ROT":
        near(rec, "rate_of_turn", msg.rate_of_turn, e["rot_dpm"], tol.get("dpm", 0.0))
        equal(rec, "status", msg.status, e["status"])
    elif t == "PASHR":
        near_tod(rec, tod(msg.timestamp), e["tod_s"], tol["tod_s"])
        near(rec, "true_heading", msg.true_heading, e["heading_deg"], tol["deg"], 360.0)
        equal(rec, "is_true_heading", msg.is_true_heading, "T")
        near(rec, "roll", msg.roll, e["roll_deg"], tol["deg"])
        near(rec, "pitch", msg.pitch, e["pitch_deg"], tol["deg"])
        near(rec, "heave", msg.heading, e["heave_m"], tol["deg"])  # pynmea2 names the heave field "heading"
        near(rec, "roll_accuracy", msg.roll_accuracy, e["sigma_roll_deg"], tol["sigma_deg"])
        near(rec, "pitch_accuracy", msg.pitch_accuracy, e["sigma_pitch_deg"], tol["sigma_deg"])
        near(rec, "heading_accuracy", msg.heading_accuracy, e["sigma_heading_deg"], tol["sigma_deg"])
        equal(rec, "aiding_status (GNSS quality)", int(msg.aiding_status), e["gnss_quality"])
        equal(rec, "imu_status (aiding)", int(msg.imu_status), e["aiding"])
    else:
        fail(rec, "unknown type in the test file")


def main():
    if len(sys.argv) != 2:
        print(__doc__)
        return 2
    records = [json.loads(line) for line in open(sys.argv[1], encoding="ascii") if line.strip()]
    if not records:
        print("no records")
        return 1
    counts = {}
    for rec in records:
        counts[rec["type"]] = counts.get(rec["type"], 0) + 1
        try:
            check(rec)
        except Exception as ex:  # a parse error is a disagreement, not a crash of the oracle
            fail(rec, f"pynmea2 raised {type(ex).__name__}: {ex}")
    # The oracle must be able to say no: a corrupted checksum has to be refused by pynmea2, and a wrong
    # expectation (quality off by one) has to be reported.
    probe = next(r for r in records if r["type"] == "GGA")
    s = probe["sentence"].strip()
    bad = s[:-2] + ("00" if s[-2:] != "00" else "01")
    try:
        pynmea2.parse(bad, check=True)
        failures.append("self-check: pynmea2 accepted a corrupted checksum")
    except pynmea2.ChecksumError:
        pass
    before = len(failures)
    wrong = json.loads(json.dumps(probe))
    wrong["expect"]["quality"] = probe["expect"]["quality"] + 1
    check(wrong)
    if len(failures) == before:
        failures.append("self-check: a wrong GGA quality was not reported")
    else:
        del failures[before:]
    for f in failures[:50]:
        print("MISMATCH", f)
    print(f"pynmea2 {pynmea2.version}: {len(records)} sentences {counts}, {len(failures)} mismatches")
    return 0 if not failures else 1


if __name__ == "__main__":
    sys.exit(main())
