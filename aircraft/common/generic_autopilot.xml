<?xml version="1.0"?>
<!--
  Generic autopilot: the inner loops of Figure 5 of Kownacki & Ambroziak (Sensors 2022) for any
  JSBSim airframe, the structure of aircraft/zagi/Systems/zagi_autopilot.xml and
  aircraft/ultrastick25e/Systems/ultrastick25e_autopilot.xml with every aircraft number a
  <property> (docs/aircraft.md, "The generic autopilot", lists them). An aircraft sets them from
  its declaration (aircraft.yaml, autopilot.settings: property -> value, written by the adapter
  after the model loads and before the trim). Canonical copy: aircraft/common/generic_autopilot.xml;
  an aircraft holds an identical copy at aircraft/<name>/Systems/generic_autopilot.xml and
  includes it with <system file="generic_autopilot"/>.

  The outer (AAPF) loop writes only the three setpoints:
    aapf/heading-setpoint-deg   true heading, deg, any value (wrapped below)
    aapf/pitch-setpoint-deg     pitch attitude, deg
    aapf/airspeed-setpoint-mps  true airspeed, m/s
  Limits (paper, Section 5), overridable at run time:
    aapf/roll-limit-deg 30, aapf/pitch-limit-deg 15, aapf/airspeed-min-mps 10, aapf/airspeed-max-mps 20
  aapf/engage: 0 = outputs zero and integrators reset (used while trimming), 1 = engaged.

  Structure (successive loop closure, Beard & McLain ch. 6):
    heading error (wrapped, on the azimuth of the air-relative velocity) - k_beta beta
      -> roll command, clipped to the roll limit, rate limited
      -> roll hold (PID on roll, damping on the Euler roll rate, roll-limit guard,
         feed-forward of the rolling moments of sideslip and yaw rate) -> aileron
    only with aapf/has-rudder = 1: yaw damper (washed-out yaw rate) and turn coordinator
      (sideslip PI, crossfeeds of the roll rate, the turn's yaw rate and its spin-up) -> rudder
    pitch setpoint clipped -> pitch hold (PID, damping on the Euler pitch rate, feed-forward of
      the lift the flight needs) -> elevator
    airspeed setpoint clipped -> airspeed hold (PI) -> throttle (every engine: the FCS sums
      aapf/throttle-cmd-norm into each engine's throttle)
    elevon mixing for a flying wing whose FCS does not mix:
      aapf/elevon-left-cmd-norm = elevator + aileron, aapf/elevon-right-cmd-norm = elevator - aileron
  Outputs are increments on the trimmed pilot commands (fcs/aileron-cmd-norm,
  fcs/elevator-cmd-norm + fcs/pitch-trim-cmd-norm, fcs/rudder-cmd-norm, fcs/throttle-cmd-norm),
  so engagement at trim is bumpless, and zero while aapf/engage = 0.
  Integrators: JSBSim pid components (kp = kd = 0) whose trigger freezes them while the surface
  or throttle they drive is saturated in the direction the error pushes (conditional-integration
  anti-windup) and resets them while aapf/engage = 0. The saturation is judged on the autopilot's
  own estimate of each total (pilot/trim command + its increment of the previous frame, clipped
  to the normalised range), so the file needs no property of the airframe's FCS.
  Gain scheduling: roll, pitch and rudder gains and the roll guard are multiplied by
  aapf/qbar-ratio = aapf/qbar-ref-pa / qbar (clipped), so they hold the loop bandwidths as the
  control power changes with qbar; the heading gain is scheduled with airspeed
  (K_psi = Va/(g tau)).
  Conventions (JSBSim's and the shipped aircraft's): + aileron rolls right wing down, + elevator
  is trailing edge down (nose down), + rudder is trailing edge left (nose left); a model with
  another convention sets aapf/aileron-sign, aapf/elevator-sign or aapf/rudder-sign to -1.
-->
<system name="generic_autopilot">

  <!-- setpoints, limits, engage (the harness writes them) -->
  <property value="0.0"> aapf/engage </property>
  <property value="0.0"> aapf/heading-setpoint-deg </property>
  <property value="0.0"> aapf/pitch-setpoint-deg </property>
  <property value="15.0"> aapf/airspeed-setpoint-mps </property>
  <property value="30.0"> aapf/roll-limit-deg </property>
  <property value="15.0"> aapf/pitch-limit-deg </property>
  <property value="10.0"> aapf/airspeed-min-mps </property>
  <property value="20.0"> aapf/airspeed-max-mps </property>

  <!-- the airframe: surface deflection at normalised command 1 [rad], sign conventions,
       rudder switch, reference dynamic pressure of the gain scaling [Pa] (137.8 Pa = 15 m/s
       at sea level) and the range of its ratio -->
  <property value="0.4363"> aapf/aileron-full-rad </property>
  <property value="0.4363"> aapf/elevator-full-rad </property>
  <property value="0.4363"> aapf/rudder-full-rad </property>
  <property value="1.0"> aapf/aileron-sign </property>
  <property value="1.0"> aapf/elevator-sign </property>
  <property value="1.0"> aapf/rudder-sign </property>
  <property value="0.0"> aapf/has-rudder </property>
  <property value="137.8"> aapf/qbar-ref-pa </property>
  <property value="0.25"> aapf/qbar-ratio-min </property>
  <property value="4.0"> aapf/qbar-ratio-max </property>

  <!-- heading and bank command; the default time constant is slower than the shipped aircraft's
       (1.2 s, 0.8 s): an untuned airframe's slower roll loop would overshoot the heading (a 45 deg
       step on the J3Cub of the jsbsim package at 25 m/s: 5.8 deg with 1.2 s, 1.2 deg with 2 s) -->
  <property value="2.0"> aapf/heading-tau-s </property>
  <property value="0.8"> aapf/roll-cmd-rate-limit-radps </property>
  <property value="0.0"> aapf/sideslip-to-roll-gain </property>
  <!-- roll hold (gains at aapf/qbar-ref-pa; rad of aileron per rad, per rad/s) -->
  <property value="1.0"> aapf/roll-kp </property>
  <property value="0.1"> aapf/roll-kd-s </property>
  <property value="0.3"> aapf/roll-ki </property>
  <property value="0.0873"> aapf/roll-int-band-rad </property>
  <property value="1.5"> aapf/roll-guard-gain </property>
  <property value="0.01745"> aapf/roll-guard-margin-rad </property>
  <!-- aileron feed-forward of the rolling moments: da_ff = (c + c_lift qbar-ratio) beta
       + (c + c_lift qbar-ratio) r b/(2V); c = -Cl_x/Cl_da, the lift part for a
       dihedral effect that grows with CL (CL ~ 1/qbar in level flight) -->
  <property value="0.0"> aapf/aileron-ff-beta-gain </property>
  <property value="0.0"> aapf/aileron-ff-beta-lift-gain </property>
  <property value="0.0"> aapf/aileron-ff-r-gain </property>
  <property value="0.0"> aapf/aileron-ff-r-lift-gain </property>
  <!-- pitch hold -->
  <property value="1.0"> aapf/pitch-kp </property>
  <property value="0.2"> aapf/pitch-kd-s </property>
  <property value="1.0"> aapf/pitch-ki </property>
  <!-- elevator feed-forward of the lift the flight needs: dde = k_dcl dCL + k_q q_turn c/(2V),
       dCL capped at aapf/turn-dcl-max -->
  <property value="0.0"> aapf/elevator-ff-dcl-gain </property>
  <property value="0.0"> aapf/elevator-ff-q-gain </property>
  <property value="1.0"> aapf/turn-dcl-max </property>
  <!-- airspeed hold (throttle per m/s, per m) -->
  <property value="0.3"> aapf/airspeed-kp </property>
  <property value="0.2"> aapf/airspeed-ki </property>
  <!-- yaw damper and turn coordinator (active only with aapf/has-rudder = 1) -->
  <property value="0.3"> aapf/yaw-damper-gain-s </property>
  <property value="1.0"> aapf/yaw-damper-washout-s </property>
  <property value="0.5"> aapf/sideslip-to-rudder-gain </property>
  <property value="0.5"> aapf/sideslip-to-rudder-ki </property>
  <!-- rudder crossfeeds: dr_ff = (c + c_lift qbar-ratio) p b/(2V) + (c + c_lift qbar-ratio)
       r_turn b/(2V) + k_acc qbar-ratio (g/V) cos(phi) p; c = -Cn_x/Cn_dr,
       k_acc = Izz/(qbar_ref S b Cn_dr) [s^2] -->
  <property value="0.0"> aapf/rudder-ff-p-gain </property>
  <property value="0.0"> aapf/rudder-ff-p-lift-gain </property>
  <property value="0.0"> aapf/rudder-ff-r-gain </property>
  <property value="0.0"> aapf/rudder-ff-r-lift-gain </property>
  <property value="0.0"> aapf/rudder-ff-accel-s2 </property>

  <channel name="common">
    <fcs_function name="aapf/vt-mps">
      <function> <product> <property> velocities/vt-fps </property> <value> 0.3048 </value> </product> </function>
    </fcs_function>
    <fcs_function name="aapf/qbar-ratio">
      <function>
        <min> <property> aapf/qbar-ratio-max </property>
          <max> <property> aapf/qbar-ratio-min </property>
            <quotient> <property> aapf/qbar-ref-pa </property>
              <max> <value> 1.0 </value> <product> <property> aero/qbar-psf </property> <value> 47.880259 </value> </product> </max>
            </quotient>
          </max>
        </min>
      </function>
    </fcs_function>
    <fcs_function name="aapf/rudder-on">
      <function> <ifthen> <gt> <property> aapf/has-rudder </property> <value> 0.5 </value> </gt>
        <value> 1.0 </value> <value> 0.0 </value> </ifthen> </function>
    </fcs_function>
  </channel>

  <channel name="heading hold">
    <!-- Azimuth of the air-relative velocity (ground velocity minus total wind): equal to the
         true heading in unsideslipped flight; it barely moves while the nose swings in a
         dutch-roll oscillation, so the heading loop does not excite it. -->
    <fcs_function name="aapf/air-course-rad">
      <function>
        <atan2>
          <difference> <property> velocities/v-east-fps </property> <property> atmosphere/total-wind-east-fps </property> </difference>
          <difference> <property> velocities/v-north-fps </property> <property> atmosphere/total-wind-north-fps </property> </difference>
        </atan2>
      </function>
    </fcs_function>
    <fcs_function name="aapf/heading-error-rad">
      <!-- wrapped error in (-pi, pi]: atan2(sin(e), cos(e)) for any setpoint value -->
      <function>
        <atan2>
          <sin> <difference>
            <product> <property> aapf/heading-setpoint-deg </property> <value> 0.017453292519943295 </value> </product>
            <property> aapf/air-course-rad </property>
          </difference> </sin>
          <cos> <difference>
            <product> <property> aapf/heading-setpoint-deg </property> <value> 0.017453292519943295 </value> </product>
            <property> aapf/air-course-rad </property>
          </difference> </cos>
        </atan2>
      </function>
    </fcs_function>
    <fcs_function name="aapf/roll-limit-rad">
      <function> <product> <abs> <property> aapf/roll-limit-deg </property> </abs> <value> 0.017453292519943295 </value> </product> </function>
    </fcs_function>
    <!-- coordinated turn psi' = (g/Va) tan(phi) ~ (g/Va) phi: phi_c = K_psi e_psi gives a first
         order heading loop of time constant tau = Va/(g K_psi), so K_psi = Va/(g tau); the
         sideslip term (k_beta, for a rudderless airframe's dutch roll) damps the sideslip
         through the turning of the velocity vector. -->
    <fcs_function name="aapf/roll-cmd-raw-rad">
      <function>
        <product> <property> aapf/engage </property>
        <min> <property> aapf/roll-limit-rad </property>
          <max> <product> <value> -1.0 </value> <property> aapf/roll-limit-rad </property> </product>
            <sum>
            <product>
              <quotient>
                <max> <value> 5.0 </value> <property> aapf/vt-mps </property> </max>
                <product> <value> 9.80665 </value> <max> <value> 0.05 </value> <property> aapf/heading-tau-s </property> </max> </product>
              </quotient>
              <property> aapf/heading-error-rad </property>
            </product>
            <product> <value> -1.0 </value> <property> aapf/sideslip-to-roll-gain </property> <property> aero/beta-rad </property> </product>
            </sum>
          </max>
        </min>
        </product>
      </function>
    </fcs_function>
    <!-- bank-command rate limit: a step of roll command would overshoot the roll limit and kick
         the dutch roll through the adverse yaw -->
    <actuator name="aapf/roll-cmd-rad">
      <input> aapf/roll-cmd-raw-rad </input>
      <rate_limit> aapf/roll-cmd-rate-limit-radps </rate_limit>
    </actuator>
  </channel>

  <channel name="roll hold">
    <fcs_function name="aapf/roll-error-rad">
      <function> <difference> <property> aapf/roll-cmd-rad </property> <property> attitude/phi-rad </property> </difference> </function>
    </fcs_function>
    <fcs_function name="aapf/roll-int-trigger">
      <function>
        <ifthen> <lt> <property> aapf/engage </property> <value> 0.5 </value> </lt>
          <value> -1.0 </value>
          <ifthen>
            <or>
              <!-- large-signal transients are left to the PD terms: the integrator only trims
                   out small steady errors (propeller torque, asymmetries) -->
              <gt> <abs> <property> aapf/roll-error-rad </property> </abs> <property> aapf/roll-int-band-rad </property> </gt>
              <and> <ge> <property> aapf/aileron-total-own-norm </property> <value> 0.999 </value> </ge>
                    <gt> <property> aapf/roll-error-rad </property> <value> 0.0 </value> </gt> </and>
              <and> <le> <property> aapf/aileron-total-own-norm </property> <value> -0.999 </value> </le>
                    <lt> <property> aapf/roll-error-rad </property> <value> 0.0 </value> </lt> </and>
            </or>
            <value> 1.0 </value> <value> 0.0 </value>
          </ifthen>
        </ifthen>
      </function>
    </fcs_function>
    <pid name="aapf/roll-int-rad">
      <input> aapf/roll-error-rad </input>
      <kp> 0.0 </kp>
      <ki> aapf/roll-ki </ki>
      <kd> 0.0 </kd>
      <trigger> aapf/roll-int-trigger </trigger>
    </pid>
    <fcs_function name="aapf/aileron-ff-rad">
      <function>
        <sum>
          <product> <property> aero/beta-rad </property>
            <sum> <property> aapf/aileron-ff-beta-gain </property>
              <product> <property> aapf/aileron-ff-beta-lift-gain </property> <property> aapf/qbar-ratio </property> </product> </sum>
          </product>
          <product> <property> aero/bi2vel </property> <property> velocities/r-aero-rad_sec </property>
            <sum> <property> aapf/aileron-ff-r-gain </property>
              <product> <property> aapf/aileron-ff-r-lift-gain </property> <property> aapf/qbar-ratio </property> </product> </sum>
          </product>
        </sum>
      </function>
    </fcs_function>
    <!-- roll-limit guard (envelope protection): beyond aapf/roll-guard-margin-rad (1 deg) inside the
         roll limit, an extra aileron of aapf/roll-guard-gain rad per rad of excess opposes further bank -->
    <fcs_function name="aapf/roll-guard-rad">
      <function>
        <product> <value> -1.0 </value> <property> aapf/roll-guard-gain </property> <property> aapf/qbar-ratio </property>
          <sum>
            <max> <value> 0.0 </value>
              <difference> <property> attitude/phi-rad </property>
                <difference> <property> aapf/roll-limit-rad </property> <property> aapf/roll-guard-margin-rad </property> </difference>
              </difference>
            </max>
            <min> <value> 0.0 </value>
              <sum> <property> attitude/phi-rad </property>
                <difference> <property> aapf/roll-limit-rad </property> <property> aapf/roll-guard-margin-rad </property> </difference>
              </sum>
            </min>
          </sum>
        </product>
      </function>
    </fcs_function>
    <fcs_function name="aapf/aileron-cmd-rad">
      <function>
        <sum>
          <property> aapf/roll-guard-rad </property>
          <property> aapf/aileron-ff-rad </property>
          <product> <property> aapf/qbar-ratio </property>
            <difference>
              <product> <property> aapf/roll-kp </property> <property> aapf/roll-error-rad </property> </product>
              <product> <property> aapf/roll-kd-s </property> <property> velocities/phidot-rad_sec </property> </product>
            </difference>
          </product>
          <property> aapf/roll-int-rad </property>
        </sum>
      </function>
    </fcs_function>
    <fcs_function name="aapf/aileron-cmd-norm">
      <function> <product> <property> aapf/engage </property> <property> aapf/aileron-sign </property>
        <quotient> <property> aapf/aileron-cmd-rad </property> <property> aapf/aileron-full-rad </property> </quotient>
      </product> </function>
    </fcs_function>
    <!-- the total the airframe sees, in the autopilot's sense (read by the next frame's trigger) -->
    <fcs_function name="aapf/aileron-total-own-norm">
      <function> <product> <property> aapf/aileron-sign </property>
        <min> <value> 1.0 </value> <max> <value> -1.0 </value>
          <sum> <property> fcs/aileron-cmd-norm </property> <property> aapf/aileron-cmd-norm </property> </sum>
        </max> </min>
      </product> </function>
    </fcs_function>
  </channel>

  <channel name="yaw damper and turn coordinator">
    <!-- Yaw damper: rudder against the washed-out body yaw rate (the washout passes the dutch
         roll and blocks the steady turn rate). Turn coordinator: rudder against sideslip,
         proportional + integral. Rudder + is trailing edge left (nose left), so
         dr = k_r r_wo - k_b beta - k_bi int(beta) + crossfeeds. -->
    <fcs_function name="aapf/yaw-washout-c1">
      <function> <quotient> <value> 1.0 </value> <max> <value> 0.1 </value> <property> aapf/yaw-damper-washout-s </property> </max> </quotient> </function>
    </fcs_function>
    <washout_filter name="aapf/yaw-rate-washout-radps">
      <input> velocities/r-rad_sec </input>
      <c1> aapf/yaw-washout-c1 </c1>
    </washout_filter>
    <fcs_function name="aapf/sideslip-int-trigger">
      <function>
        <ifthen> <or> <lt> <property> aapf/engage </property> <value> 0.5 </value> </lt>
                      <lt> <property> aapf/rudder-on </property> <value> 0.5 </value> </lt> </or>
          <value> -1.0 </value>
          <ifthen>
            <or>
              <and> <ge> <property> aapf/rudder-total-own-norm </property> <value> 0.999 </value> </ge>
                    <lt> <property> aero/beta-rad </property> <value> 0.0 </value> </lt> </and>
              <and> <le> <property> aapf/rudder-total-own-norm </property> <value> -0.999 </value> </le>
                    <gt> <property> aero/beta-rad </property> <value> 0.0 </value> </gt> </and>
            </or>
            <value> 1.0 </value> <value> 0.0 </value>
          </ifthen>
        </ifthen>
      </function>
    </fcs_function>
    <pid name="aapf/sideslip-int-rad">
      <input> aero/beta-rad </input>
      <kp> 0.0 </kp>
      <ki> aapf/sideslip-to-rudder-ki </ki>
      <kd> 0.0 </kd>
      <trigger> aapf/sideslip-int-trigger </trigger>
    </pid>
    <fcs_function name="aapf/r-turn-rad_sec">
      <!-- the steady turn's yaw rate (g/V) sin(phi) cos(theta) -->
      <function>
        <product>
          <quotient> <value> 9.80665 </value> <max> <value> 5.0 </value> <property> aapf/vt-mps </property> </max> </quotient>
          <sin> <property> attitude/phi-rad </property> </sin>
          <cos> <property> attitude/theta-rad </property> </cos>
        </product>
      </function>
    </fcs_function>
    <fcs_function name="aapf/rudder-ff-rad">
      <function>
        <sum>
          <product> <property> aero/bi2vel </property>
            <sum>
              <product> <property> velocities/p-aero-rad_sec </property>
                <sum> <property> aapf/rudder-ff-p-gain </property>
                  <product> <property> aapf/rudder-ff-p-lift-gain </property> <property> aapf/qbar-ratio </property> </product> </sum>
              </product>
              <product> <property> aapf/r-turn-rad_sec </property>
                <sum> <property> aapf/rudder-ff-r-gain </property>
                  <product> <property> aapf/rudder-ff-r-lift-gain </property> <property> aapf/qbar-ratio </property> </product> </sum>
              </product>
            </sum>
          </product>
          <!-- the yaw moment that spins the turn rate up, Izz r_turn' with r_turn' = (g/V) cos(phi) p -->
          <product> <property> aapf/rudder-ff-accel-s2 </property> <property> aapf/qbar-ratio </property>
            <quotient> <value> 9.80665 </value> <max> <value> 5.0 </value> <property> aapf/vt-mps </property> </max> </quotient>
            <cos> <property> attitude/phi-rad </property> </cos>
            <property> velocities/p-rad_sec </property>
          </product>
        </sum>
      </function>
    </fcs_function>
    <fcs_function name="aapf/rudder-cmd-rad">
      <function>
        <difference>
          <sum>
          <property> aapf/rudder-ff-rad </property>
          <product> <property> aapf/qbar-ratio </property>
            <difference>
              <product> <property> aapf/yaw-damper-gain-s </property> <property> aapf/yaw-rate-washout-radps </property> </product>
              <product> <property> aapf/sideslip-to-rudder-gain </property> <property> aero/beta-rad </property> </product>
            </difference>
          </product>
          </sum>
          <property> aapf/sideslip-int-rad </property>
        </difference>
      </function>
    </fcs_function>
    <fcs_function name="aapf/rudder-cmd-norm">
      <function> <product> <property> aapf/engage </property> <property> aapf/rudder-on </property> <property> aapf/rudder-sign </property>
        <quotient> <property> aapf/rudder-cmd-rad </property> <property> aapf/rudder-full-rad </property> </quotient>
      </product> </function>
    </fcs_function>
    <fcs_function name="aapf/rudder-total-own-norm">
      <function> <product> <property> aapf/rudder-sign </property>
        <min> <value> 1.0 </value> <max> <value> -1.0 </value>
          <sum> <property> fcs/rudder-cmd-norm </property> <property> aapf/rudder-cmd-norm </property> </sum>
        </max> </min>
      </product> </function>
    </fcs_function>
  </channel>

  <channel name="pitch hold">
    <fcs_function name="aapf/pitch-limit-rad">
      <function> <product> <abs> <property> aapf/pitch-limit-deg </property> </abs> <value> 0.017453292519943295 </value> </product> </function>
    </fcs_function>
    <fcs_function name="aapf/pitch-cmd-rad">
      <function>
        <min> <property> aapf/pitch-limit-rad </property>
          <max> <product> <value> -1.0 </value> <property> aapf/pitch-limit-rad </property> </product>
            <product> <property> aapf/pitch-setpoint-deg </property> <value> 0.017453292519943295 </value> </product>
          </max>
        </min>
      </function>
    </fcs_function>
    <fcs_function name="aapf/pitch-error-rad">
      <function> <difference> <property> aapf/pitch-cmd-rad </property> <property> attitude/theta-rad </property> </difference> </function>
    </fcs_function>
    <!-- Lift feed-forward (turn compensation and the change of trim with airspeed): the lift
         coefficient a level, possibly turning flight needs now, W/(qbar S cos phi), minus its
         value latched at the trim, and the turn's body pitch rate (g/Va) tan(phi) sin(phi)
         cos(theta); their elevator (aapf/elevator-ff-*-gain) solves the airframe's CL and Cm
         balance (docs/aircraft.md). Bank clipped to +-1.2 rad to keep 1/cos finite. -->
    <fcs_function name="aapf/phi-comp-rad">
      <function> <min> <value> 1.2 </value> <max> <value> -1.2 </value> <property> attitude/phi-rad </property> </max> </min> </function>
    </fcs_function>
    <fcs_function name="aapf/q-turn-rad_sec">
      <function>
        <product>
          <quotient> <value> 32.174 </value> <max> <value> 16.4 </value> <property> velocities/vt-fps </property> </max> </quotient>
          <tan> <property> aapf/phi-comp-rad </property> </tan>
          <sin> <property> aapf/phi-comp-rad </property> </sin>
          <cos> <property> attitude/theta-rad </property> </cos>
        </product>
      </function>
    </fcs_function>
    <fcs_function name="aapf/cl-level">
      <function>
        <quotient> <property> inertia/weight-lbs </property>
          <product> <max> <value> 0.1 </value> <property> aero/qbar-psf </property> </max> <property> metrics/Sw-sqft </property>
            <cos> <property> aapf/phi-comp-rad </property> </cos> </product>
        </quotient>
      </function>
    </fcs_function>
    <fcs_function name="aapf/cl-trim">
      <function>
        <ifthen> <lt> <property> aapf/engage </property> <value> 0.5 </value> </lt>
          <property> aapf/cl-level </property>
          <property> aapf/cl-trim </property>
        </ifthen>
      </function>
    </fcs_function>
    <fcs_function name="aapf/turn-dcl">
      <function>
        <min> <property> aapf/turn-dcl-max </property>
          <difference> <property> aapf/cl-level </property> <property> aapf/cl-trim </property> </difference>
        </min>
      </function>
    </fcs_function>
    <fcs_function name="aapf/elevator-ff-rad">
      <function>
        <sum>
          <product> <property> aapf/elevator-ff-dcl-gain </property> <property> aapf/turn-dcl </property> </product>
          <product> <property> aapf/elevator-ff-q-gain </property> <property> aero/ci2vel </property> <property> aapf/q-turn-rad_sec </property> </product>
        </sum>
      </function>
    </fcs_function>
    <fcs_function name="aapf/pitch-int-trigger">
      <!-- own elevator total -1 is full nose-up: freeze when it is there and more nose-up is asked -->
      <function>
        <ifthen> <lt> <property> aapf/engage </property> <value> 0.5 </value> </lt>
          <value> -1.0 </value>
          <ifthen>
            <or>
              <and> <le> <property> aapf/elevator-total-own-norm </property> <value> -0.999 </value> </le>
                    <gt> <property> aapf/pitch-error-rad </property> <value> 0.0 </value> </gt> </and>
              <and> <ge> <property> aapf/elevator-total-own-norm </property> <value> 0.999 </value> </ge>
                    <lt> <property> aapf/pitch-error-rad </property> <value> 0.0 </value> </lt> </and>
            </or>
            <value> 1.0 </value> <value> 0.0 </value>
          </ifthen>
        </ifthen>
      </function>
    </fcs_function>
    <pid name="aapf/pitch-int-rad">
      <input> aapf/pitch-error-rad </input>
      <kp> 0.0 </kp>
      <ki> aapf/pitch-ki </ki>
      <kd> 0.0 </kd>
      <trigger> aapf/pitch-int-trigger </trigger>
    </pid>
    <fcs_function name="aapf/elevator-cmd-rad">
      <!-- positive elevator is nose down, so the error terms enter with a minus sign -->
      <function>
        <sum>
          <product> <property> aapf/qbar-ratio </property>
            <difference>
              <product> <property> aapf/pitch-kd-s </property> <property> velocities/thetadot-rad_sec </property> </product>
              <product> <property> aapf/pitch-kp </property> <property> aapf/pitch-error-rad </property> </product>
            </difference>
          </product>
          <product> <value> -1.0 </value> <property> aapf/pitch-int-rad </property> </product>
          <property> aapf/elevator-ff-rad </property>
        </sum>
      </function>
    </fcs_function>
    <fcs_function name="aapf/elevator-cmd-norm">
      <function> <product> <property> aapf/engage </property> <property> aapf/elevator-sign </property>
        <quotient> <property> aapf/elevator-cmd-rad </property> <property> aapf/elevator-full-rad </property> </quotient>
      </product> </function>
    </fcs_function>
    <fcs_function name="aapf/elevator-total-own-norm">
      <function> <product> <property> aapf/elevator-sign </property>
        <min> <value> 1.0 </value> <max> <value> -1.0 </value>
          <sum> <property> fcs/elevator-cmd-norm </property> <property> fcs/pitch-trim-cmd-norm </property>
                <property> aapf/elevator-cmd-norm </property> </sum>
        </max> </min>
      </product> </function>
    </fcs_function>
  </channel>

  <channel name="elevon mixing">
    <!-- for a flying wing whose FCS does not mix: each elevon's increment, normalised to the
         deflection of aapf/elevator-full-rad = aapf/aileron-full-rad (set both to the elevon's) -->
    <fcs_function name="aapf/elevon-left-cmd-norm">
      <function> <sum> <property> aapf/elevator-cmd-norm </property> <property> aapf/aileron-cmd-norm </property> </sum> </function>
    </fcs_function>
    <fcs_function name="aapf/elevon-right-cmd-norm">
      <function> <difference> <property> aapf/elevator-cmd-norm </property> <property> aapf/aileron-cmd-norm </property> </difference> </function>
    </fcs_function>
  </channel>

  <channel name="airspeed hold">
    <fcs_function name="aapf/airspeed-cmd-mps">
      <function>
        <min> <property> aapf/airspeed-max-mps </property>
          <max> <property> aapf/airspeed-min-mps </property> <property> aapf/airspeed-setpoint-mps </property> </max>
        </min>
      </function>
    </fcs_function>
    <fcs_function name="aapf/airspeed-error-mps">
      <function> <difference> <property> aapf/airspeed-cmd-mps </property> <property> aapf/vt-mps </property> </difference> </function>
    </fcs_function>
    <fcs_function name="aapf/airspeed-int-trigger">
      <function>
        <ifthen> <lt> <property> aapf/engage </property> <value> 0.5 </value> </lt>
          <value> -1.0 </value>
          <ifthen>
            <or>
              <and> <ge> <property> aapf/throttle-total-own-norm </property> <value> 0.999 </value> </ge>
                    <gt> <property> aapf/airspeed-error-mps </property> <value> 0.0 </value> </gt> </and>
              <and> <le> <property> aapf/throttle-total-own-norm </property> <value> 0.001 </value> </le>
                    <lt> <property> aapf/airspeed-error-mps </property> <value> 0.0 </value> </lt> </and>
            </or>
            <value> 1.0 </value> <value> 0.0 </value>
          </ifthen>
        </ifthen>
      </function>
    </fcs_function>
    <pid name="aapf/airspeed-int-norm">
      <input> aapf/airspeed-error-mps </input>
      <kp> 0.0 </kp>
      <ki> aapf/airspeed-ki </ki>
      <kd> 0.0 </kd>
      <trigger> aapf/airspeed-int-trigger </trigger>
    </pid>
    <fcs_function name="aapf/throttle-cmd-norm">
      <function>
        <product> <property> aapf/engage </property>
          <sum>
            <product> <property> aapf/airspeed-kp </property> <property> aapf/airspeed-error-mps </property> </product>
            <property> aapf/airspeed-int-norm </property>
          </sum>
        </product>
      </function>
    </fcs_function>
    <fcs_function name="aapf/throttle-total-own-norm">
      <function>
        <min> <value> 1.0 </value> <max> <value> 0.0 </value>
          <sum> <property> fcs/throttle-cmd-norm </property> <property> aapf/throttle-cmd-norm </property> </sum>
        </max> </min>
      </function>
    </fcs_function>
  </channel>

</system>
