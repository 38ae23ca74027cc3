#!/usr/bin/env python3
"""Writes missions/ais/lane_traffic.csv: AIS position reports in the MarineCadastre archive format
(MMSI,BaseDateTime,LAT,LON,SOG,COG,Heading,VesselName,...) of ships crossing the thesis's traffic
lane (local x 60..110, y -270..90 m about 55.70 N, 12.60 E) for missions/ais/lane.yaml.

This traffic is synthetic: no recording of real ships in a 50 m lane near the thesis's geometry
ships with any package the setup may install. It is written the way archives are (reports every
~10 s with jitter, class B ships without heading, a ship with a long gap, one that falls silent),
so that the replay path is exactly the one real archives take. Deterministic (seed 13).
    python3 scripts/ais_lane_traffic.py > missions/ais/lane_traffic.csv
"""
import math
import random
import sys

LAT0, LON0 = 55.70, 12.60
A, F = 6378137.0, 1 / 298.257223563
E2 = F * (2 - F)
phi = math.radians(LAT0)
M = A * (1 - E2) / (1 - E2 * math.sin(phi) ** 2) ** 1.5  # meridional radius of curvature
N = A / math.sqrt(1 - E2 * math.sin(phi) ** 2)            # prime vertical radius
T0 = 1714557600  # 2024-05-01T10:00:00Z


def latlon(x, y):
    return LAT0 + math.degrees(y / M), LON0 + math.degrees(x / (N * math.cos(phi)))


def iso(t):
    import datetime
    return datetime.datetime.fromtimestamp(t, datetime.timezone.utc).strftime("%Y-%m-%dT%H:%M:%S")


def main():
    rng = random.Random(13)
    rows = []
    t_spawn = -200.0
    k = 0
    while t_spawn < 2400:
        k += 1
        south = k % 2 == 1
        x = rng.uniform(64, 106)
        speed = round(rng.uniform(1.0, 5.0), 1)  # m/s
        y0, y1 = (400.0, -600.0) if south else (-600.0, 400.0)
        cog = 180.0 if south else 0.0
        mmsi = 219000000 + 101 * k
        class_b = k % 5 == 0
        silent_at = 0.45 if k == 7 else None  # ship 7 stops reporting halfway
        gap = (0.3, 0.3 + 90 / (1000 / speed)) if k == 4 else None  # ship 4: a 90 s gap
        name = "" if class_b else "LANE %02d" % k
        length = "" if class_b else str(rng.choice([12, 18, 25, 40]))
        dur = abs(y1 - y0) / speed
        t = t_spawn
        while t <= t_spawn + dur:
            u = (t - t_spawn) / dur
            if silent_at is not None and u > silent_at:
                break
            if not (gap and gap[0] < u < gap[1]):
                y = y0 + u * (y1 - y0)
                drift = 1.5 * math.sin(t / 40.0 + k)  # a little cross-track wander
                lat, lon = latlon(x + drift, y)
                sog_kn = speed / 0.514444 + rng.uniform(-0.1, 0.1)
                heading = "511" if class_b else "%.0f" % ((cog + rng.uniform(-2, 2)) % 360)
                rows.append((T0 + t, mmsi, lat, lon, sog_kn, (cog + rng.uniform(-1.5, 1.5)) % 360, heading, name, length,
                             "B" if class_b else "A"))
            t += rng.uniform(8.0, 12.0) if not class_b else rng.uniform(25.0, 35.0)
        t_spawn += rng.uniform(30, 70)
    rows.sort()
    out = sys.stdout
    out.write("MMSI,BaseDateTime,LAT,LON,SOG,COG,Heading,VesselName,IMO,CallSign,VesselType,Status,Length,Width,Draft,Cargo,TransceiverClass\n")
    for t, mmsi, lat, lon, sog, cog, heading, name, length, cls in rows:
        out.write("%d,%s,%.6f,%.6f,%.1f,%.1f,%s,%s,,,%s,0,%s,,,,%s\n" % (mmsi, iso(t), lat, lon, sog, cog, heading, name,
                                                                       "" if cls == "B" else "70", length, cls))


if __name__ == "__main__":
    main()
