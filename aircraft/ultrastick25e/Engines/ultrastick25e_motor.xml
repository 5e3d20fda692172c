<?xml version="1.0"?>
<!--
  E-flite Power 25 brushless outrunner of the Ultra Stick 25e model (ultrastick25e.xml).

  Source: UASLab/OpenFlight, Simulation/Config/UltraStick25e/ParamDef_UltraStick25e.m,
  "Motor polynomial model. Input throttle, output power in watts. EFlite Power 25, AEM wind
  tunnel test data Jan 2011" (Castle Creations ICE Lite 50 controller):
      P(dt) = 174.46 dt^2 + 70.135 dt - 4.39  W,   P(1) = 240.2 W.
  JSBSim's electric engine delivers shaft power = throttle * <power>, linear in its throttle.
  DEPARTURE: instead of a quadratic throttle map we rate the engine at the source's full
  power, 240.2 W, and read JSBSim's throttle (fcs/throttle-cmd-norm, fcs/throttle-pos-norm)
  as the fraction of that power. The speed controller command dt that gives a power
  fraction f is the root of P(dt) = 240.2 f, e.g. f = 0.10 -> dt = 0.30, f = 0.31 -> dt = 0.50,
  f = 0.54 -> dt = 0.70. Every throttle figure of this model (trim tables, autopilot) is a
  power fraction; the airspeed loop sees a linear actuator, which is what a power map gives.
  The source also caps the motor speed at 1256 rad/s (12 000 rpm); the propeller of
  Engines/ultrastick25e_prop.xml reaches 8 900 rpm static at full power, so the cap never acts
  and is not modelled.
-->
<electric_engine name="ultrastick25e_motor">
  <power unit="WATTS"> 240.2 </power>
</electric_engine>
