"""Generate the <aerodynamics> section of ultrastick25e.xml and the propeller tables of
Engines/ultrastick25e_prop.xml from the source numbers in source_data.py.

Run from the project root: ``.venv/bin/python aircraft/ultrastick25e/tools/make_aero.py``
(rewrites the text between the GENERATED markers of both files; numpy only).

Model (the source's own, ParamDef_UltraStick25e.m / its Simulink aero block):
  C = C_zero(V) + C_alpha(V) alpha + C_beta-term(V, beta) + C_p(V) p_hat + C_q(V) q_hat
      + C_r(V) r_hat + C_de(V) de + C_daL(V) daL + C_daR(V) daR + C_dr(V) dr
  with C_zero = C_tot - sum(derivative * trim value of the row), and
  CD = CD_vis + (CL - CL_minD(V))^2 / (pi AR osw(V)) + CD_de de + CD_daL daL + CD_daR daR,
  CL_minD = CL_tot - sqrt(CD_ind pi AR osw) (the source's own definition).
The sideslip term is the integral over beta of the source's C_beta(V, beta) columns
(trapezoidal, exact for a piecewise-linear C_beta), so that its slope at each tabulated
beta is the source's derivative there; beyond +-10 deg it continues with the end slope
to +-20 deg (JSBSim holds the table's end value beyond that).
"""

from __future__ import annotations

import math
import re
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import source_data as sd  # noqa: E402

AC = HERE.parent
V = np.array(sd.V_MPS, float)
A_T = np.array(sd.ALPHA_TRIM)
DE_T = np.array(sd.DELEV_TRIM)
AR = sd.SPAN_M**2 / sd.AREA_M2
# Propeller inertia used (Engines/ultrastick25e_prop.xml) vs the source's measured one; the
# excess's gyroscopic moment H = I_excess omega along body x is cancelled in pitch (-r H) and
# yaw (+q H): coefficient I_excess [slug ft^2] * 2 pi / 60 per rpm.
PROP_I_USED = 3.0e-4
SLUG_FT2_PER_KG_M2 = 1.0 / 1.3558179483314004
GYRO_K = (PROP_I_USED - sd.PROP_JMP) * SLUG_FT2_PER_KG_M2 * 2.0 * math.pi / 60.0


def zero_terms():
    cl0 = np.array(sd.CL["tot"]) - np.array(sd.CL["alpha"]) * A_T - np.array(sd.CL["delev"]) * DE_T
    cm0 = -np.array(sd.CM["alpha"]) * A_T - np.array(sd.CM["delev"]) * DE_T
    osw = np.array(sd.CD["osw"])
    clmind = np.array(sd.CL["tot"]) - np.sqrt(np.array(sd.CD["ind"]) * math.pi * AR * osw)
    return cl0, cm0, clmind, math.pi * AR * osw


def beta_integral(rows):
    """F(V, beta) = int_0^beta C_beta(V, b) db at beta = -20, -10, -5, 0, 5, 10, 20 deg."""
    b = np.array(sd.BETA_RAD)
    out = []
    for row in rows:
        d = np.array(row, float)
        f = np.zeros(5)
        for j in (3, 4):
            f[j] = f[j - 1] + 0.5 * (d[j] + d[j - 1]) * (b[j] - b[j - 1])
        for j in (1, 0):
            f[j] = f[j + 1] - 0.5 * (d[j] + d[j + 1]) * (b[j + 1] - b[j])
        ext = math.radians(20.0) - b[4]
        out.append([f[0] - d[0] * ext, *f, f[4] + d[4] * ext])
    return [math.radians(-20.0), *b, math.radians(20.0)], out


def table1(values, fmt="{:.6g}"):
    lines = ["<table>", "  <independentVar lookup=\"row\">aero/ultrastick/vt-mps</independentVar>", "  <tableData>"]
    for v, y in zip(V, values):
        lines.append(f"    {v:4.0f}  {fmt.format(y)}")
    lines += ["  </tableData>", "</table>"]
    return lines


def table2(betas, rows):
    lines = ["<table>", "  <independentVar lookup=\"row\">aero/ultrastick/vt-mps</independentVar>",
             "  <independentVar lookup=\"column\">aero/beta-rad</independentVar>", "  <tableData>",
             "          " + " ".join(f"{b:10.5f}" for b in betas)]
    for v, r in zip(V, rows):
        lines.append(f"    {v:4.0f}  " + " ".join(f"{x:10.6f}" for x in r))
    lines += ["  </tableData>", "</table>"]
    return lines


def coef(name, desc, factors, table_lines):
    if not factors:
        return const_table_fn(name, desc, table_lines)
    body = [f"<function name=\"aero/ultrastick/{name}\">", f"  <description> {desc} </description>", "  <product>"]
    body += [f"    <property> {f} </property>" for f in factors]
    body += ["    " + ln for ln in table_lines]
    body += ["  </product>", "</function>"]
    return body


def const_table_fn(name, desc, table_lines):
    return [f"<function name=\"aero/ultrastick/{name}\">", f"  <description> {desc} </description>"] + [
        "  " + ln for ln in table_lines] + ["</function>"]


def aero_xml() -> str:
    cl0, cm0, clmind, piaro = zero_terms()
    P, Q, R = "velocities/p-aero-rad_sec", "velocities/q-aero-rad_sec", "velocities/r-aero-rad_sec"
    AL, DE, DAL, DAR, DR = ("aero/alpha-rad", "fcs/elevator-pos-rad", "fcs/left-aileron-pos-rad",
                            "fcs/right-aileron-pos-rad", "fcs/rudder-pos-rad")
    BI, CI = "aero/bi2vel", "aero/ci2vel"
    out: list[str] = []
    out += ["<function name=\"aero/ultrastick/vt-mps\">",
            "  <description> true airspeed, m/s: the source's table row variable </description>",
            "  <product> <property> velocities/vt-fps </property> <value> 0.3048 </value> </product>",
            "</function>"]
    groups = {}
    betas, fb = None, {}
    for k in ("CL", "Cm", "CY", "Cl", "Cn"):
        betas, fb[k] = beta_integral(sd.BETA_DERIVS[k])
    # lift
    groups["CL"] = [
        ("CL-zero", "CL_zero = CL_tot - CL_alpha alpha_trim - CL_de de_trim", [], cl0),
        ("CL-alpha", "CL_alpha alpha", [AL], sd.CL["alpha"]),
        ("CL-beta", "int CL_beta dbeta (even in beta)", [], ("2d", fb["CL"])),
        ("CL-q", "CL_q q c/(2V)", [CI, Q], sd.CL["qHat"]),
        ("CL-de", "CL_de de", [DE], sd.CL["delev"]),
        ("CL-daL", "CL_daL daL", [DAL], sd.CL["dailL"]),
        ("CL-daR", "CL_daR daR", [DAR], sd.CL["dailR"]),
    ]
    groups["CY"] = [
        ("CY-beta", "int CY_beta dbeta", [], ("2d", fb["CY"])),
        ("CY-p", "CY_p p b/(2V)", [BI, P], sd.CY["pHat"]),
        ("CY-r", "CY_r r b/(2V)", [BI, R], sd.CY["rHat"]),
        ("CY-daL", "CY_daL daL", [DAL], sd.CY["dailL"]),
        ("CY-daR", "CY_daR daR", [DAR], sd.CY["dailR"]),
        ("CY-dr", "CY_dr dr", [DR], sd.CY["drud"]),
    ]
    groups["Cl"] = [
        ("Cl-beta", "int Cl_beta dbeta", [], ("2d", fb["Cl"])),
        ("Cl-p", "Cl_p p b/(2V)", [BI, P], sd.CROLL["pHat"]),
        ("Cl-r", "Cl_r r b/(2V)", [BI, R], sd.CROLL["rHat"]),
        ("Cl-daL", "Cl_daL daL", [DAL], sd.CROLL["dailL"]),
        ("Cl-daR", "Cl_daR daR", [DAR], sd.CROLL["dailR"]),
        ("Cl-dr", "Cl_dr dr", [DR], sd.CROLL["drud"]),
    ]
    groups["Cm"] = [
        ("Cm-zero", "Cm_zero = -Cm_alpha alpha_trim - Cm_de de_trim (Cm_tot = 0 at the source's trim)", [], cm0),
        ("Cm-alpha", "Cm_alpha alpha", [AL], sd.CM["alpha"]),
        ("Cm-beta", "int Cm_beta dbeta (even in beta)", [], ("2d", fb["Cm"])),
        ("Cm-q", "Cm_q q c/(2V)", [CI, Q], sd.CM["qHat"]),
        ("Cm-de", "Cm_de de", [DE], sd.CM["delev"]),
        ("Cm-daL", "Cm_daL daL", [DAL], sd.CM["dailL"]),
        ("Cm-daR", "Cm_daR daR", [DAR], sd.CM["dailR"]),
    ]
    groups["Cn"] = [
        ("Cn-beta", "int Cn_beta dbeta", [], ("2d", fb["Cn"])),
        ("Cn-p", "Cn_p p b/(2V)", [BI, P], sd.CN["pHat"]),
        ("Cn-r", "Cn_r r b/(2V)", [BI, R], sd.CN["rHat"]),
        ("Cn-daL", "Cn_daL daL", [DAL], sd.CN["dailL"]),
        ("Cn-daR", "Cn_daR daR", [DAR], sd.CN["dailR"]),
        ("Cn-dr", "Cn_dr dr", [DR], sd.CN["drud"]),
    ]
    for g, terms in groups.items():
        out.append(f"<!-- ==================== {g} ==================== -->")
        for name, desc, factors, data in terms:
            if isinstance(data, tuple):
                out += coef(name, desc, factors, table2(betas, data[1]))
            else:
                out += coef(name, desc, factors, table1(data))
        out.append(f"<function name=\"aero/ultrastick/{g}\">")
        out.append(f"  <description> total {g} </description>")
        out.append("  <sum>")
        out += [f"    <property> aero/ultrastick/{name} </property>" for name, *_ in terms]
        out += ["  </sum>", "</function>"]
    # drag
    out.append("<!-- ==================== CD ==================== -->")
    out += const_table_fn("CL-minD", "CL at minimum drag, CL_tot - sqrt(CD_ind pi AR osw)", table1(clmind))
    out += const_table_fn("pi-AR-osw", f"pi AR osw, AR = b^2/S = {AR:.4f}", table1(piaro))
    out += ["<function name=\"aero/ultrastick/CD-induced\">",
            "  <description> (CL - CL_minD)^2 / (pi AR osw) </description>",
            "  <quotient>",
            "    <pow> <difference> <property> aero/ultrastick/CL </property> <property> aero/ultrastick/CL-minD </property> </difference> <value> 2.0 </value> </pow>",
            "    <property> aero/ultrastick/pi-AR-osw </property>",
            "  </quotient>", "</function>"]
    cd_terms = [("CD-de", "CD_de de", [DE], sd.CD["delev"]), ("CD-daL", "CD_daL daL", [DAL], sd.CD["dailL"]),
                ("CD-daR", "CD_daR daR", [DAR], sd.CD["dailR"])]
    for name, desc, factors, data in cd_terms:
        out += coef(name, desc, factors, table1(data))
    out += ["<function name=\"aero/ultrastick/CD\">", "  <description> total CD </description>", "  <sum>",
            f"    <value> {sd.CD_VIS} </value>", "    <property> aero/ultrastick/CD-induced </property>"]
    out += [f"    <property> aero/ultrastick/{n} </property>" for n, *_ in cd_terms]
    out += ["  </sum>", "</function>"]
    # axes
    axes = [("DRAG", "CD", "metrics/Sw-sqft", None), ("SIDE", "CY", "metrics/Sw-sqft", None),
            ("LIFT", "CL", "metrics/Sw-sqft", None), ("ROLL", "Cl", "metrics/Sw-sqft", "metrics/bw-ft"),
            ("PITCH", "Cm", "metrics/Sw-sqft", "metrics/cbarw-ft"), ("YAW", "Cn", "metrics/Sw-sqft", "metrics/bw-ft")]
    for axis, c, s, l in axes:
        out.append(f"<axis name=\"{axis}\">")
        out.append(f"  <function name=\"aero/{'force' if l is None else 'moment'}/ultrastick-{c}\">")
        out.append(f"    <description> qbar S {'' if l is None else ('b ' if 'bw' in l else 'c ')}{c} </description>")
        out.append("    <product> <property> aero/qbar-psf </property> <property> " + s + " </property>"
                   + (f" <property> {l} </property>" if l else "") + f" <property> aero/ultrastick/{c} </property> </product>")
        out.append("  </function>")
        if axis in ("PITCH", "YAW"):
            # header note 11: cancel the excess propeller inertia's gyroscopic moment
            k, rate = (-GYRO_K, "velocities/r-rad_sec") if axis == "PITCH" else (GYRO_K, "velocities/q-rad_sec")
            out += [f"  <function name=\"aero/moment/ultrastick-{axis.lower()}-gyro-correction\">",
                    "    <description> cancels the excess propeller inertia's gyroscopic moment (header note 11) </description>",
                    f"    <product> <value> {k:.5g} </value> <property> propulsion/engine/propeller-rpm </property>"
                    f" <property> {rate} </property> </product>",
                    "  </function>"]
        out.append("</axis>")
    return "\n".join("    " + ln for ln in out)


def prop_tables() -> str:
    j = np.round(np.arange(0.0, 0.801, 0.05), 2)
    ct = np.polyval(sd.PROP_CT, j)
    cp = np.polyval(sd.PROP_CP, j)
    # beyond the fitted range (J > 0.8): continue with the slope at J = 0.8 (windmilling)
    dct = np.polyval(np.polyder(sd.PROP_CT), 0.8)
    dcp = np.polyval(np.polyder(sd.PROP_CP), 0.8)
    jx = np.array([1.0, 1.2])
    j = np.concatenate([j, jx])
    ct = np.concatenate([ct, ct[-1] + dct * (jx - 0.8)])
    cp = np.concatenate([cp, cp[-1] + dcp * (jx - 0.8)])
    lines = []
    for name, col in (("C_THRUST", ct), ("C_POWER", cp)):
        lines.append(f"  <table name=\"{name}\" type=\"internal\">")
        lines.append("    <tableData>")
        lines += [f"      {a:5.2f}  {b: .5f}" for a, b in zip(j, col)]
        lines += ["    </tableData>", "  </table>"]
    return "\n".join(lines)


def replace_between(path: Path, text: str) -> None:
    src = path.read_text()
    pat = re.compile(r"(<!-- BEGIN GENERATED[^\n]*-->\n).*?([ \t]*<!-- END GENERATED -->)", re.S)
    if not pat.search(src):
        raise SystemExit(f"no GENERATED markers in {path}")
    path.write_text(pat.sub(lambda m: m.group(1) + text + "\n" + m.group(2), src, count=1))


if __name__ == "__main__":
    replace_between(AC / "ultrastick25e.xml", aero_xml())
    replace_between(AC / "Engines" / "ultrastick25e_prop.xml", prop_tables())
    cl0, cm0, clmind, piaro = zero_terms()
    print("V     CL_zero   Cm_zero   CL_minD   pi AR osw")
    for v, a, b, c, d in zip(V, cl0, cm0, clmind, piaro):
        print(f"{v:4.0f}  {a:8.5f}  {b:8.5f}  {c:8.5f}  {d:8.4f}")
