<?xml version="1.0"?>
<!--
  Electric motor of the Zagi model (aircraft/zagi/zagi.xml).

  JSBSim's electric engine delivers shaft power = throttle * <power>, independent of
  RPM; the propeller (zagi_prop.xml) settles at the RPM where it absorbs that power.

  Power rating: derived, not published. Requirement: full-throttle level speed of about
  24 m/s (so that 20 m/s, the top of the paper's 10-20 m/s envelope, trims with margin
  left for the airspeed loop). At 24 m/s sea level the Zagi model's drag is 6.0 N
  (CL = 0.168, alpha = 0.032 rad, elevon -0.127 rad, CD = 0.066, qS = 91.3 N).
  With the propeller model of zagi_prop.xml (actuator disk, exit velocity
  Ve = sqrt(Va^2 + T / (0.5 rho S_prop)) = 29.8 m/s, induced efficiency 0.8) the shaft
  power for T = 6.0 N is P = T (Va + Ve) / 2 / 0.8 = 6.0 * 26.9 / 1.6 = 203 W.
  Rounded to 200 W: a typical 2212-size outrunner on a 3S pack, which is what Zagi-class
  flying wings (span 1.2-1.5 m) fly with.
-->
<electric_engine name="zagi_motor">
  <power unit="WATTS"> 200.0 </power>
</electric_engine>
