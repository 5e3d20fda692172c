<?xml version="1.0"?>
<!--
  Fixed-pitch pusher propeller of the Zagi model (aircraft/zagi/zagi.xml).

  Source: Beard & McLain, "Small Unmanned Aircraft" (2012), eq. (4.18) and Appendix E,
  Table E.1 (Zagi: S_prop = 0.0314 m^2, C_prop = 1.0). Beard's thrust model is
      T = 0.5 rho S_prop C_prop ((k_motor delta_t)^2 - Va^2),
  which with C_prop = 1 is actuator-disk momentum theory with slipstream exit speed
  Ve = k_motor delta_t. Beard's k_motor = 20 m/s gives no thrust at 20 m/s, so instead of
  a fixed exit speed per throttle we let JSBSim find the propeller RPM n (rev/s) from
  the shaft power and take the exit speed proportional to the blade speed, Ve = c n D:
    D      = 2 sqrt(S_prop / pi) = 0.200 m (an 8-inch propeller)
    c      = 0.90, the zero-thrust advance ratio J0 (a pitch/diameter ratio of about
             0.75, e.g. an 8x6 propeller, has J0 of about 0.9)
    C_T(J) = T / (rho n^2 D^4) = (pi/8) C_prop (c^2 - J^2)      (Beard's law, exact)
    C_P(J) = P / (rho n^3 D^5) = C_T(J) (c + J) / (2 eta)
  where the ideal (momentum) power is T (Va + Ve)/2 and eta = 0.8 is an assumed
  induced-to-shaft efficiency (profile losses). The tables below are these formulas
  sampled at dJ = 0.05 (generated with numpy, printed to 5 decimals). Beyond J = c the
  propeller windmills (negative thrust and power).
  Inertia: the physical estimate is (1/12) m D^2 for a 15 g blade (5e-5 kg m^2) plus as
  much again for the outrunner's rotor, about 1e-4 kg m^2. JSBSim's trim, however, finds
  the propeller's steady state by explicit time marching with a fixed 0.5 s step
  (FGPropulsion::GetSteadyState, in.TotalDeltaT = 0.5), which diverges unless
  0.5 s * (dP_req/domega)/(I omega) < 2. Over this propeller's operating range
  (dP_req/domega up to 0.63 W s/rad at omega about 550 rad/s) that needs I > 3e-4 kg m^2.
  We use 5e-4 kg m^2, a numerical requirement, not a measured value. Consequence: the
  RPM (thrust) time constant is about 0.6 s at cruise instead of about 0.12 s, i.e. a
  slower, conservative throttle response for the airspeed loop. The five-times-too-large
  gyroscopic moment this inertia would cause is cancelled down to the physical value by
  two moment terms in zagi.xml (header note 9).
-->
<propeller name="zagi_prop">
  <ixx unit="KG*M2"> 5.0e-4 </ixx>
  <diameter unit="M"> 0.200 </diameter>
  <numblades> 2 </numblades>
  <gearratio> 1.0 </gearratio>

  <table name="C_THRUST" type="internal">
    <tableData>
         0.00   0.31809
         0.05   0.31710
         0.10   0.31416
         0.15   0.30925
         0.20   0.30238
         0.25   0.29354
         0.30   0.28274
         0.35   0.26998
         0.40   0.25525
         0.45   0.23856
         0.50   0.21991
         0.55   0.19929
         0.60   0.17671
         0.65   0.15217
         0.70   0.12566
         0.75   0.09719
         0.80   0.06676
         0.85   0.03436
         0.90   0.00000
         0.95  -0.03632
         1.00  -0.07461
         1.05  -0.11486
         1.10  -0.15708
         1.15  -0.20126
         1.20  -0.24740
    </tableData>
  </table>

  <table name="C_POWER" type="internal">
    <tableData>
         0.00   0.17892
         0.05   0.18828
         0.10   0.19635
         0.15   0.20295
         0.20   0.20789
         0.25   0.21098
         0.30   0.21206
         0.35   0.21092
         0.40   0.20739
         0.45   0.20129
         0.50   0.19242
         0.55   0.18061
         0.60   0.16567
         0.65   0.14742
         0.70   0.12566
         0.75   0.10023
         0.80   0.07093
         0.85   0.03758
         0.90   0.00000
         0.95  -0.04200
         1.00  -0.08860
         1.05  -0.13999
         1.10  -0.19635
         1.15  -0.25786
         1.20  -0.32471
    </tableData>
  </table>
</propeller>
