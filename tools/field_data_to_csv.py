#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Convert gliderflight's data/gliderflight_data.npy (smerckel/gliderflight, MIT) to the
documented CSV data/field/comet_2016.csv (every sample kept; units in the header).

    git --git-dir=<gliderflight.git> show 0ad087b:data/gliderflight_data.npy > /tmp/gf.npy
    /usr/bin/python3 tools/field_data_to_csv.py /tmp/gf.npy data/field/comet_2016.csv

The array is 6 x N: time [s since 1970], pressure [bar], pitch [rad], buoyancy drive [cm^3],
in-situ density [kg/m^3], ADCP speed through water [m/s] (NaN where the ADCP gave none)."""
import sys

import numpy as np

COLUMNS = ("time_s", "pressure_bar", "pitch_rad", "buoyancy_drive_cm3", "density_kg_m3",
           "adcp_speed_m_s")


def main(argv):
    if len(argv) != 3:
        sys.stderr.write("usage: field_data_to_csv.py <gliderflight_data.npy> <out.csv>\n")
        return 2
    a = np.load(argv[1])
    if a.ndim != 2 or a.shape[0] != 6:
        sys.stderr.write(f"expected a 6 x N array, got shape {a.shape}\n")
        return 1
    with open(argv[2], "w", newline="\n") as f:
        f.write("# Slocum glider Comet, Baltic Sea, 2016-06-23 (Merckelbach et al. 2019, JTECH 36)\n")
        f.write("# source: github.com/smerckel/gliderflight data/gliderflight_data.npy (MIT licence,"
                " see LICENSE.gliderflight)\n")
        f.write("# time [s, UNIX epoch], pressure [bar], pitch [rad, nose-up +], buoyancy drive"
                " [cm^3, + buoyant], in-situ density [kg/m^3], ADCP speed through water [m/s,"
                " nan: none]\n")
        f.write(",".join(COLUMNS) + "\n")
        for row in a.T:
            t, p, pitch, bd, rho, u = row
            us = "nan" if np.isnan(u) else f"{u:.6g}"
            f.write(f"{t:.6f},{p:.6g},{pitch:.8g},{bd:.7g},{rho:.8g},{us}\n")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
