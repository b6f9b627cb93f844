#!/usr/bin/env python3
"""Writes the spreadsheet-shaped input corpus of tests/inputs.rs (run from this folder).

Each family has a plain file (UTF-8, LF, commas, decimal points, the documented
header) and the same data as spreadsheets and devices write it; tests/inputs.rs
reads every one to the same numbers as the plain file. Values are rounded the
same way in every file, so the numbers agree to rounding of the unit conversion.
"""
import math

def profile_rows(a0=0, a1=360, step=2):
    for a in range(a0, a1, step):
        r = math.radians(a)
        yield a, 5.0 * math.cos(3 * r + 0.4) + 10.0 * math.cos(20 * r) + 2.0 * math.sin(27 * r)

def put(name, text, encoding="utf-8", newline="\n", bom=b""):
    data = text.replace("\n", newline).encode(encoding)
    open(name, "wb").write(bom + data)

def table(header, rows, sep=",", dec="."):
    out = [header]
    for r in rows:
        out.append(sep.join(c if isinstance(c, str) else f"{c}".replace(".", dec) for c in r))
    return "\n".join(out) + "\n"

um = lambda v: round(v, 4)
P = [(a, um(v)) for a, v in profile_rows()]
# Plain.
put("profile-plain.csv", table("angle_deg,deviation_um", P))
# A German Excel export: Windows-1252 (° and µ in the header), ';', decimal commas, CRLF.
put("profile-excel-de.csv", table("Angle [°];Deviation [µm]", P, ";", ","), "cp1252", "\r\n")
# Excel's "Unicode text": UTF-16 LE with its mark, tabs, decimal commas, CRLF.
put("profile-unicode-text.txt", table("angle_deg\tdeviation_um", P, "\t", ","), "utf-16-le", "\r\n", b"\xff\xfe")
# UTF-16 BE with its mark, commas.
put("profile-utf16be.csv", table("angle_deg,deviation_um", P), "utf-16-be", "\n", b"\xfe\xff")
# UTF-8 with a byte-order mark ("CSV UTF-8"), units in brackets, CRLF.
put("profile-utf8-bom.csv", table("Angle (deg),Deviation (µm)", P), "utf-8", "\r\n", b"\xef\xbb\xbf")
# Old Mac line ends (CR only), Latin-1 header.
put("profile-cr.csv", table("ANGLE_DEG,deviation_µm", P), "latin-1", "\r")
# Every cell quoted, a units row under the header, quoted decimal commas in a comma file.
put("profile-quoted.csv", '"Angle","Deviation"\n"deg","µm"\n' + "".join(f'"{a}","{str(v).replace(".", ",")}"\n' for a, v in P))
# Another column order, case, a sample number and a temperature the reader ignores.
put("profile-columns.csv", table("Sample,Temperature_C,Deviation_um,ANGLE_DEG", [(i, 21.5, v, a) for i, (a, v) in enumerate(P)]))
# Radians and millimetres.
put("profile-radians-mm.csv", table("angle_rad,deviation_mm", [(repr(math.radians(a)), repr(v / 1000)) for a, v in P]))
# −180 … 180 (the same wheel places).
put("profile-pm180.csv", table("angle_deg,deviation_um", sorted(((a - 360 if a >= 180 else a), v) for a, v in P)))
# A measuring device's overlap: 0 … 364°, the last three repeating the first.
put("profile-overlap.csv", table("angle_deg,deviation_um", P + [(a + 360, v) for a, v in P[:3]]))
# Arc lengths on a 915 mm wheel.
c = math.pi * 915.0
put("profile-arc-915.csv", table("arc_mm,deviation_um", [(repr(a / 360 * c), v) for a, v in P]))

# Fleets: IDs with commas, quotes and non-ASCII letters.
F = [('Tz 401 "Süd", axle 1', 905.5, 250), ("Tz 401 Süd, axle 2", 880.25, 200), ("B-7", 915, 300),
     ("Wagen 12 \u00e4 links", 860.75, 160)]
def fleet_table(sep=",", dec="."):
    def q(s):
        return '"' + s.replace('"', '""') + '"' if any(x in s for x in ',;"\t') else s
    return "\n".join(["wheel_id" + sep + "diameter_mm" + sep + "speed_kmh"] +
                     [sep.join([q(i), f"{d}".replace(".", dec), f"{v}"]) for i, d, v in F]) + "\n"
put("fleet-plain.csv", fleet_table())
put("fleet-excel-de.csv", fleet_table(";", ",").replace("wheel_id;diameter_mm;speed_kmh", "Wheel ID;Diameter [mm];Speed (km/h)"), "cp1252", "\r\n")
put("fleet-unicode-text.txt", fleet_table("\t", ","), "utf-16-le", "\r\n", b"\xff\xfe")

# Field records.
R = [(915, 300, 20), (900, 280, 21), (880.5, 250, 23), (860, 200, 28), (920, 320, 19)]
put("records-plain.csv", table("diameter_mm,speed_kmh,order", R))
put("records-excel-de.csv", table("Diameter [mm];Speed [km/h];Order", R, ";", ","), "cp1252", "\r\n")
put("records-tab-bom.csv", table("order\tspeed_kmh\tdiameter_mm", [(o, v, d) for d, v, o in R], "\t", ","), "utf-8", "\n", b"\xef\xbb\xbf")
