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
    ap/heading-setpoint-deg   true heading, deg, any value (wrapped below)
    ap/pitch-setpoint-deg     pitch attitude, deg
    ap/airspeed-setpoint-mps  true airspeed, m/s
  Limits (paper, Section 5), overridable at run time:
    ap/roll-limit-deg 30, ap/pitch-limit-deg 15, ap/airspeed-min-mps 10, ap/airspeed-max-mps 20
  ap/engage: 0 = outputs zero and integrators reset (used while trimming), 1 = engaged.

  Structure (successive loop closure, Beard & McLain ch. 6):
    heading error (wrapped, on the azimuth of the air-relative velocity) - k_beta beta
      -> roll command, clipped to the roll limit, rate limited
      -> roll hold (PID on roll, damping on the Euler roll rate, roll-limit guard,
         feed-forward of the rolling moments of sideslip and yaw rate) -> aileron
    only with ap/has-rudder = 1: yaw damper (washed-out yaw rate) and turn coordinator
      (sideslip PI, crossfeeds of the roll rate, the turn's yaw rate and its spin-up) -> rudder
    pitch setpoint clipped -> pitch hold (PID, damping on the Euler pitch rate, feed-forward of
      the lift the flight needs) -> elevator
    airspeed setpoint clipped -> airspeed hold (PI) -> throttle (every engine: the FCS sums
      ap/throttle-cmd-norm into each engine's throttle)
    elevon mixing for a flying wing whose FCS does not mix:
      ap/elevon-left-cmd-norm = elevator + aileron, ap/elevon-right-cmd-norm = elevator - aileron
  Outputs are increments on the trimmed pilot commands (fcs/aileron-cmd-norm,
  fcs/elevator-cmd-norm + fcs/pitch-trim-cmd-norm, fcs/rudder-cmd-norm, fcs/throttle-cmd-norm),
  so engagement at trim is bumpless, and zero while ap/engage = 0.
  Integrators: JSBSim pid components (kp = kd = 0) whose trigger freezes them while the surface
  or throttle they drive is saturated in the direction the error pushes (conditional-integration
  anti-windup) and resets them while ap/engage = 0. The saturation is judged on the autopilot's
  own estimate of each total (pilot/trim command + its increment of the previous frame, clipped
  to the normalised range), so the file needs no property of the airframe's FCS.
  Gain scheduling: roll, pitch and rudder gains and the roll guard are multiplied by
  ap/qbar-ratio = ap/qbar-ref-pa / qbar (clipped), so they hold the loop bandwidths as the
  control power changes with qbar; the heading gain is scheduled with airspeed
  (K_psi = Va/(g tau)).
  Conventions (JSBSim's and the shipped aircraft's): + aileron rolls right wing down, + elevator
  is trailing edge down (nose down), + rudder is trailing edge left (nose left); a model with
  another convention sets ap/aileron-sign, ap/elevator-sign or ap/rudder-sign to -1.
-->
<system name="generic_autopilot">

  <!-- setpoints, limits, engage (the harness writes them) -->
  <property value="0.0"> ap/engage </property>
  <property value="0.0"> ap/heading-setpoint-deg </property>
  <property value="0.0"> ap/pitch-setpoint-deg </property>
  <property value="15.0"> ap/airspeed-setpoint-mps </property>
  <property value="30.0"> ap/roll-limit-deg </property>
  <property value="15.0"> ap/pitch-limit-deg </property>
  <property value="10.0"> ap/airspeed-min-mps </property>
  <property value="20.0"> ap/airspeed-max-mps </property>

  <!-- the airframe: surface deflection at normalised command 1 [rad], sign conventions,
       rudder switch, reference dynamic pressure of the gain scaling [Pa] (137.8 Pa = 15 m/s
       at sea level) and the range of its ratio -->
  <property value="0.4363"> ap/aileron-full-rad </property>
  <property value="0.4363"> ap/elevator-full-rad </property>
  <property value="0.4363"> ap/rudder-full-rad </property>
  <property value="1.0"> ap/aileron-sign </property>
  <property value="1.0"> ap/elevator-sign </property>
  <property value="1.0"> ap/rudder-sign </property>
  <property value="0.0"> ap/has-rudder </property>
  <property value="137.8"> ap/qbar-ref-pa </property>
  <property value="0.25"> ap/qbar-ratio-min </property>
  <property value="4.0"> ap/qbar-ratio-max </property>

  <!-- heading and bank command; the default time constant is slower than the shipped aircraft's
       (1.2 s, 0.8 s): an untuned airframe's slower roll loop would overshoot the heading (a 45 deg
       step on the J3Cub of the jsbsim package at 25 m/s: 5.8 deg with 1.2 s, 1.2 deg with 2 s) -->
  <property value="2.0"> ap/heading-tau-s </property>
  <property value="0.8"> ap/roll-cmd-rate-limit-radps </property>
  <property value="0.0"> ap/sideslip-to-roll-gain </property>
  <!-- roll hold (gains at ap/qbar-ref-pa; rad of aileron per rad, per rad/s) -->
  <property value="1.0"> ap/roll-kp </property>
  <property value="0.1"> ap/roll-kd-s </property>
  <property value="0.3"> ap/roll-ki </property>
  <property value="0.0873"> ap/roll-int-band-rad </property>
  <property value="1.5"> ap/roll-guard-gain </property>
  <property value="0.01745"> ap/roll-guard-margin-rad </property>
  <!-- aileron feed-forward of the rolling moments: da_ff = (c + c_lift qbar-ratio) beta
       + (c + c_lift qbar-ratio) r b/(2V); c = -Cl_x/Cl_da, the lift part for a
       dihedral effect that grows with CL (CL ~ 1/qbar in level flight) -->
  <property value="0.0"> ap/aileron-ff-beta-gain </property>
  <property value="0.0"> ap/aileron-ff-beta-lift-gain </property>
  <property value="0.0"> ap/aileron-ff-r-gain </property>
  <property value="0.0"> ap/aileron-ff-r-lift-gain </property>
  <!-- pitch hold -->
  <property value="1.0"> ap/pitch-kp </property>
  <property value="0.2"> ap/pitch-kd-s </property>
  <property value="1.0"> ap/pitch-ki </property>
  <!-- elevator feed-forward of the lift the flight needs: dde = k_dcl dCL + k_q q_turn c/(2V),
       dCL capped at ap/turn-dcl-max -->
  <property value="0.0"> ap/elevator-ff-dcl-gain </property>
  <property value="0.0"> ap/elevator-ff-q-gain </property>
  <property value="1.0"> ap/turn-dcl-max </property>
  <!-- airspeed hold (throttle per m/s, per m) -->
  <property value="0.3"> ap/airspeed-kp </property>
  <property value="0.2"> ap/airspeed-ki </property>
  <!-- yaw damper and turn coordinator (active only with ap/has-rudder = 1) -->
  <property value="0.3"> ap/yaw-damper-gain-s </property>
  <property value="1.0"> ap/yaw-damper-washout-s </property>
  <property value="0.5"> ap/sideslip-to-rudder-gain </property>
  <property value="0.5"> ap/sideslip-to-rudder-ki </property>
  <!-- rudder crossfeeds: dr_ff = (c + c_lift qbar-ratio) p b/(2V) + (c + c_lift qbar-ratio)
       r_turn b/(2V) + k_acc qbar-ratio (g/V) cos(phi) p; c = -Cn_x/Cn_dr,
       k_acc = Izz/(qbar_ref S b Cn_dr) [s^2] -->
  <property value="0.0"> ap/rudder-ff-p-gain </property>
  <property value="0.0"> ap/rudder-ff-p-lift-gain </property>
  <property value="0.0"> ap/rudder-ff-r-gain </property>
  <property value="0.0"> ap/rudder-ff-r-lift-gain </property>
  <property value="0.0"> ap/rudder-ff-accel-s2 </property>

  <channel name="common">
    <fcs_function name="ap/vt-mps">
      <function> <product> <property> velocities/vt-fps </property> <value> 0.3048 </value> </product> </function>
    </fcs_function>
    <fcs_function name="ap/qbar-ratio">
      <function>
        <min> <property> ap/qbar-ratio-max </property>
          <max> <property> ap/qbar-ratio-min </property>
            <quotient> <property> ap/qbar-ref-pa </property>
              <max> <value> 1.0 </value> <product> <property> aero/qbar-psf </property> <value> 47.880259 </value> </product> </max>
            </quotient>
          </max>
        </min>
      </function>
    </fcs_function>
    <fcs_function name="ap/rudder-on">
      <function> <ifthen> <gt> <property> ap/has-rudder </property> <value> 0.5 </value> </gt>
        <value> 1.0 </value> <value> 0.0 </value> </ifthen> </function>
    </fcs_function>
  </channel>

  <channel name="heading hold">
    <!-- Azimuth of the air-relative velocity (ground velocity minus total wind): equal to the
         true heading in unsideslipped flight; it barely moves while the nose swings in a
         dutch-roll oscillation, so the heading loop does not excite it. -->
    <fcs_function name="ap/air-course-rad">
      <function>
        <atan2>
          <difference> <property> velocities/v-east-fps </property> <property> atmosphere/total-wind-east-fps </property> </difference>
          <difference> <property> velocities/v-north-fps </property> <property> atmosphere/total-wind-north-fps </property> </difference>
        </atan2>
      </function>
    </fcs_function>
    <fcs_function name="ap/heading-error-rad">
      <!-- wrapped error in (-pi, pi]: atan2(sin(e), cos(e)) for any setpoint value -->
      <function>
        <atan2>
          <sin> <difference>
            <product> <property> ap/heading-setpoint-deg </property> <value> 0.017453292519943295 </value> </product>
            <property> ap/air-course-rad </property>
          </difference> </sin>
          <cos> <difference>
            <product> <property> ap/heading-setpoint-deg </property> <value> 0.017453292519943295 </value> </product>
            <property> ap/air-course-rad </property>
          </difference> </cos>
        </atan2>
      </function>
    </fcs_function>
    <fcs_function name="ap/roll-limit-rad">
      <function> <product> <abs> <property> ap/roll-limit-deg </property> </abs> <value> 0.017453292519943295 </value> </product> </function>
    </fcs_function>
    <!-- coordinated turn psi' = (g/Va) tan(phi) ~ (g/Va) phi: phi_c = K_psi e_psi gives a first
         order heading loop of time constant tau = Va/(g K_psi), so K_psi = Va/(g tau); the
         sideslip term (k_beta, for a rudderless airframe's dutch roll) damps the sideslip
         through the turning of the velocity vector. -->
    <fcs_function name="ap/roll-cmd-raw-rad">
      <function>
        <product> <property> ap/engage </property>
        <min> <property> ap/roll-limit-rad </property>
          <max> <product> <value> -1.0 </value> <property> ap/roll-limit-rad </property> </product>
            <sum>
            <product>
              <quotient>
                <max> <value> 5.0 </value> <property> ap/vt-mps </property> </max>
                <product> <value> 9.80665 </value> <max> <value> 0.05 </value> <property> ap/heading-tau-s </property> </max> </product>
              </quotient>
              <property> ap/heading-error-rad </property>
            </product>
            <product> <value> -1.0 </value> <property> ap/sideslip-to-roll-gain </property> <property> aero/beta-rad </property> </product>
            </sum>
          </max>
        </min>
        </product>
      </function>
    </fcs_function>
    <!-- bank-command rate limit: a step of roll command would overshoot the roll limit and kick
         the dutch roll through the adverse yaw -->
    <actuator name="ap/roll-cmd-rad">
      <input> ap/roll-cmd-raw-rad </input>
      <rate_limit> ap/roll-cmd-rate-limit-radps </rate_limit>
    </actuator>
  </channel>

  <channel name="roll hold">
    <fcs_function name="ap/roll-error-rad">
      <function> <difference> <property> ap/roll-cmd-rad </property> <property> attitude/phi-rad </property> </difference> </function>
    </fcs_function>
    <fcs_function name="ap/roll-int-trigger">
      <function>
        <ifthen> <lt> <property> ap/engage </property> <value> 0.5 </value> </lt>
          <value> -1.0 </value>
          <ifthen>
            <or>
              <!-- large-signal transients are left to the PD terms: the integrator only trims
                   out small steady errors (propeller torque, asymmetries) -->
              <gt> <abs> <property> ap/roll-error-rad </property> </abs> <property> ap/roll-int-band-rad </property> </gt>
              <and> <ge> <property> ap/aileron-total-own-norm </property> <value> 0.999 </value> </ge>
                    <gt> <property> ap/roll-error-rad </property> <value> 0.0 </value> </gt> </and>
              <and> <le> <property> ap/aileron-total-own-norm </property> <value> -0.999 </value> </le>
                    <lt> <property> ap/roll-error-rad </property> <value> 0.0 </value> </lt> </and>
            </or>
            <value> 1.0 </value> <value> 0.0 </value>
          </ifthen>
        </ifthen>
      </function>
    </fcs_function>
    <pid name="ap/roll-int-rad">
      <input> ap/roll-error-rad </input>
      <kp> 0.0 </kp>
      <ki> ap/roll-ki </ki>
      <kd> 0.0 </kd>
      <trigger> ap/roll-int-trigger </trigger>
    </pid>
    <fcs_function name="ap/aileron-ff-rad">
      <function>
        <sum>
          <product> <property> aero/beta-rad </property>
            <sum> <property> ap/aileron-ff-beta-gain </property>
              <product> <property> ap/aileron-ff-beta-lift-gain </property> <property> ap/qbar-ratio </property> </product> </sum>
          </product>
          <product> <property> aero/bi2vel </property> <property> velocities/r-aero-rad_sec </property>
            <sum> <property> ap/aileron-ff-r-gain </property>
              <product> <property> ap/aileron-ff-r-lift-gain </property> <property> ap/qbar-ratio </property> </product> </sum>
          </product>
        </sum>
      </function>
    </fcs_function>
    <!-- roll-limit guard (envelope protection): beyond ap/roll-guard-margin-rad (1 deg) inside the
         roll limit, an extra aileron of ap/roll-guard-gain rad per rad of excess opposes further bank -->
    <fcs_function name="ap/roll-guard-rad">
      <function>
        <product> <value> -1.0 </value> <property> ap/roll-guard-gain </property> <property> ap/qbar-ratio </property>
          <sum>
            <max> <value> 0.0 </value>
              <difference> <property> attitude/phi-rad </property>
                <difference> <property> ap/roll-limit-rad </property> <property> ap/roll-guard-margin-rad </property> </difference>
              </difference>
            </max>
            <min> <value> 0.0 </value>
              <sum> <property> attitude/phi-rad </property>
                <difference> <property> ap/roll-limit-rad </property> <property> ap/roll-guard-margin-rad </property> </difference>
              </sum>
            </min>
          </sum>
        </product>
      </function>
    </fcs_function>
    <fcs_function name="ap/aileron-cmd-rad">
      <function>
        <sum>
          <property> ap/roll-guard-rad </property>
          <property> ap/aileron-ff-rad </property>
          <product> <property> ap/qbar-ratio </property>
            <difference>
              <product> <property> ap/roll-kp </property> <property> ap/roll-error-rad </property> </product>
              <product> <property> ap/roll-kd-s </property> <property> velocities/phidot-rad_sec </property> </product>
            </difference>
          </product>
          <property> ap/roll-int-rad </property>
        </sum>
      </function>
    </fcs_function>
    <fcs_function name="ap/aileron-cmd-norm">
      <function> <product> <property> ap/engage </property> <property> ap/aileron-sign </property>
        <quotient> <property> ap/aileron-cmd-rad </property> <property> ap/aileron-full-rad </property> </quotient>
      </product> </function>
    </fcs_function>
    <!-- the total the airframe sees, in the autopilot's sense (read by the next frame's trigger) -->
    <fcs_function name="ap/aileron-total-own-norm">
      <function> <product> <property> ap/aileron-sign </property>
        <min> <value> 1.0 </value> <max> <value> -1.0 </value>
          <sum> <property> fcs/aileron-cmd-norm </property> <property> ap/aileron-cmd-norm </property> </sum>
        </max> </min>
      </product> </function>
    </fcs_function>
  </channel>

  <channel name="yaw damper and turn coordinator">
    <!-- Yaw damper: rudder against the washed-out body yaw rate (the washout passes the dutch
         roll and blocks the steady turn rate). Turn coordinator: rudder against sideslip,
         proportional + integral. Rudder + is trailing edge left (nose left), so
         dr = k_r r_wo - k_b beta - k_bi int(beta) + crossfeeds. -->
    <fcs_function name="ap/yaw-washout-c1">
      <function> <quotient> <value> 1.0 </value> <max> <value> 0.1 </value> <property> ap/yaw-damper-washout-s </property> </max> </quotient> </function>
    </fcs_function>
    <washout_filter name="ap/yaw-rate-washout-radps">
      <input> velocities/r-rad_sec </input>
      <c1> ap/yaw-washout-c1 </c1>
    </washout_filter>
    <fcs_function name="ap/sideslip-int-trigger">
      <function>
        <ifthen> <or> <lt> <property> ap/engage </property> <value> 0.5 </value> </lt>
                      <lt> <property> ap/rudder-on </property> <value> 0.5 </value> </lt> </or>
          <value> -1.0 </value>
          <ifthen>
            <or>
              <and> <ge> <property> ap/rudder-total-own-norm </property> <value> 0.999 </value> </ge>
                    <lt> <property> aero/beta-rad </property> <value> 0.0 </value> </lt> </and>
              <and> <le> <property> ap/rudder-total-own-norm </property> <value> -0.999 </value> </le>
                    <gt> <property> aero/beta-rad </property> <value> 0.0 </value> </gt> </and>
            </or>
            <value> 1.0 </value> <value> 0.0 </value>
          </ifthen>
        </ifthen>
      </function>
    </fcs_function>
    <pid name="ap/sideslip-int-rad">
      <input> aero/beta-rad </input>
      <kp> 0.0 </kp>
      <ki> ap/sideslip-to-rudder-ki </ki>
      <kd> 0.0 </kd>
      <trigger> ap/sideslip-int-trigger </trigger>
    </pid>
    <fcs_function name="ap/r-turn-rad_sec">
      <!-- the steady turn's yaw rate (g/V) sin(phi) cos(theta) -->
      <function>
        <product>
          <quotient> <value> 9.80665 </value> <max> <value> 5.0 </value> <property> ap/vt-mps </property> </max> </quotient>
          <sin> <property> attitude/phi-rad </property> </sin>
          <cos> <property> attitude/theta-rad </property> </cos>
        </product>
      </function>
    </fcs_function>
    <fcs_function name="ap/rudder-ff-rad">
      <function>
        <sum>
          <product> <property> aero/bi2vel </property>
            <sum>
              <product> <property> velocities/p-aero-rad_sec </property>
                <sum> <property> ap/rudder-ff-p-gain </property>
                  <product> <property> ap/rudder-ff-p-lift-gain </property> <property> ap/qbar-ratio </property> </product> </sum>
              </product>
              <product> <property> ap/r-turn-rad_sec </property>
                <sum> <property> ap/rudder-ff-r-gain </property>
                  <product> <property> ap/rudder-ff-r-lift-gain </property> <property> ap/qbar-ratio </property> </product> </sum>
              </product>
            </sum>
          </product>
          <!-- the yaw moment that spins the turn rate up, Izz r_turn' with r_turn' = (g/V) cos(phi) p -->
          <product> <property> ap/rudder-ff-accel-s2 </property> <property> ap/qbar-ratio </property>
            <quotient> <value> 9.80665 </value> <max> <value> 5.0 </value> <property> ap/vt-mps </property> </max> </quotient>
            <cos> <property> attitude/phi-rad </property> </cos>
            <property> velocities/p-rad_sec </property>
          </product>
        </sum>
      </function>
    </fcs_function>
    <fcs_function name="ap/rudder-cmd-rad">
      <function>
        <difference>
          <sum>
          <property> ap/rudder-ff-rad </property>
          <product> <property> ap/qbar-ratio </property>
            <difference>
              <product> <property> ap/yaw-damper-gain-s </property> <property> ap/yaw-rate-washout-radps </property> </product>
              <product> <property> ap/sideslip-to-rudder-gain </property> <property> aero/beta-rad </property> </product>
            </difference>
          </product>
          </sum>
          <property> ap/sideslip-int-rad </property>
        </difference>
      </function>
    </fcs_function>
    <fcs_function name="ap/rudder-cmd-norm">
      <function> <product> <property> ap/engage </property> <property> ap/rudder-on </property> <property> ap/rudder-sign </property>
        <quotient> <property> ap/rudder-cmd-rad </property> <property> ap/rudder-full-rad </property> </quotient>
      </product> </function>
    </fcs_function>
    <fcs_function name="ap/rudder-total-own-norm">
      <function> <product> <property> ap/rudder-sign </property>
        <min> <value> 1.0 </value> <max> <value> -1.0 </value>
          <sum> <property> fcs/rudder-cmd-norm </property> <property> ap/rudder-cmd-norm </property> </sum>
        </max> </min>
      </product> </function>
    </fcs_function>
  </channel>

  <channel name="pitch hold">
    <fcs_function name="ap/pitch-limit-rad">
      <function> <product> <abs> <property> ap/pitch-limit-deg </property> </abs> <value> 0.017453292519943295 </value> </product> </function>
    </fcs_function>
    <fcs_function name="ap/pitch-cmd-rad">
      <function>
        <min> <property> ap/pitch-limit-rad </property>
          <max> <product> <value> -1.0 </value> <property> ap/pitch-limit-rad </property> </product>
            <product> <property> ap/pitch-setpoint-deg </property> <value> 0.017453292519943295 </value> </product>
          </max>
        </min>
      </function>
    </fcs_function>
    <fcs_function name="ap/pitch-error-rad">
      <function> <difference> <property> ap/pitch-cmd-rad </property> <property> attitude/theta-rad </property> </difference> </function>
    </fcs_function>
    <!-- Lift feed-forward (turn compensation and the change of trim with airspeed): the lift
         coefficient a level, possibly turning flight needs now, W/(qbar S cos phi), minus its
         value latched at the trim, and the turn's body pitch rate (g/Va) tan(phi) sin(phi)
         cos(theta); their elevator (ap/elevator-ff-*-gain) solves the airframe's CL and Cm
         balance (docs/aircraft.md). Bank clipped to +-1.2 rad to keep 1/cos finite. -->
    <fcs_function name="ap/phi-comp-rad">
      <function> <min> <value> 1.2 </value> <max> <value> -1.2 </value> <property> attitude/phi-rad </property> </max> </min> </function>
    </fcs_function>
    <fcs_function name="ap/q-turn-rad_sec">
      <function>
        <product>
          <quotient> <value> 32.174 </value> <max> <value> 16.4 </value> <property> velocities/vt-fps </property> </max> </quotient>
          <tan> <property> ap/phi-comp-rad </property> </tan>
          <sin> <property> ap/phi-comp-rad </property> </sin>
          <cos> <property> attitude/theta-rad </property> </cos>
        </product>
      </function>
    </fcs_function>
    <fcs_function name="ap/cl-level">
      <function>
        <quotient> <property> inertia/weight-lbs </property>
          <product> <max> <value> 0.1 </value> <property> aero/qbar-psf </property> </max> <property> metrics/Sw-sqft </property>
            <cos> <property> ap/phi-comp-rad </property> </cos> </product>
        </quotient>
      </function>
    </fcs_function>
    <fcs_function name="ap/cl-trim">
      <function>
        <ifthen> <lt> <property> ap/engage </property> <value> 0.5 </value> </lt>
          <property> ap/cl-level </property>
          <property> ap/cl-trim </property>
        </ifthen>
      </function>
    </fcs_function>
    <fcs_function name="ap/turn-dcl">
      <function>
        <min> <property> ap/turn-dcl-max </property>
          <difference> <property> ap/cl-level </property> <property> ap/cl-trim </property> </difference>
        </min>
      </function>
    </fcs_function>
    <fcs_function name="ap/elevator-ff-rad">
      <function>
        <sum>
          <product> <property> ap/elevator-ff-dcl-gain </property> <property> ap/turn-dcl </property> </product>
          <product> <property> ap/elevator-ff-q-gain </property> <property> aero/ci2vel </property> <property> ap/q-turn-rad_sec </property> </product>
        </sum>
      </function>
    </fcs_function>
    <fcs_function name="ap/pitch-int-trigger">
      <!-- own elevator total -1 is full nose-up: freeze when it is there and more nose-up is asked -->
      <function>
        <ifthen> <lt> <property> ap/engage </property> <value> 0.5 </value> </lt>
          <value> -1.0 </value>
          <ifthen>
            <or>
              <and> <le> <property> ap/elevator-total-own-norm </property> <value> -0.999 </value> </le>
                    <gt> <property> ap/pitch-error-rad </property> <value> 0.0 </value> </gt> </and>
              <and> <ge> <property> ap/elevator-total-own-norm </property> <value> 0.999 </value> </ge>
                    <lt> <property> ap/pitch-error-rad </property> <value> 0.0 </value> </lt> </and>
            </or>
            <value> 1.0 </value> <value> 0.0 </value>
          </ifthen>
        </ifthen>
      </function>
    </fcs_function>
    <pid name="ap/pitch-int-rad">
      <input> ap/pitch-error-rad </input>
      <kp> 0.0 </kp>
      <ki> ap/pitch-ki </ki>
      <kd> 0.0 </kd>
      <trigger> ap/pitch-int-trigger </trigger>
    </pid>
    <fcs_function name="ap/elevator-cmd-rad">
      <!-- positive elevator is nose down, so the error terms enter with a minus sign -->
      <function>
        <sum>
          <product> <property> ap/qbar-ratio </property>
            <difference>
              <product> <property> ap/pitch-kd-s </property> <property> velocities/thetadot-rad_sec </property> </product>
              <product> <property> ap/pitch-kp </property> <property> ap/pitch-error-rad </property> </product>
            </difference>
          </product>
          <product> <value> -1.0 </value> <property> ap/pitch-int-rad </property> </product>
          <property> ap/elevator-ff-rad </property>
        </sum>
      </function>
    </fcs_function>
    <fcs_function name="ap/elevator-cmd-norm">
      <function> <product> <property> ap/engage </property> <property> ap/elevator-sign </property>
        <quotient> <property> ap/elevator-cmd-rad </property> <property> ap/elevator-full-rad </property> </quotient>
      </product> </function>
    </fcs_function>
    <fcs_function name="ap/elevator-total-own-norm">
      <function> <product> <property> ap/elevator-sign </property>
        <min> <value> 1.0 </value> <max> <value> -1.0 </value>
          <sum> <property> fcs/elevator-cmd-norm </property> <property> fcs/pitch-trim-cmd-norm </property>
                <property> ap/elevator-cmd-norm </property> </sum>
        </max> </min>
      </product> </function>
    </fcs_function>
  </channel>

  <channel name="elevon mixing">
    <!-- for a flying wing whose FCS does not mix: each elevon's increment, normalised to the
         deflection of ap/elevator-full-rad = ap/aileron-full-rad (set both to the elevon's) -->
    <fcs_function name="ap/elevon-left-cmd-norm">
      <function> <sum> <property> ap/elevator-cmd-norm </property> <property> ap/aileron-cmd-norm </property> </sum> </function>
    </fcs_function>
    <fcs_function name="ap/elevon-right-cmd-norm">
      <function> <difference> <property> ap/elevator-cmd-norm </property> <property> ap/aileron-cmd-norm </property> </difference> </function>
    </fcs_function>
  </channel>

  <channel name="airspeed hold">
    <fcs_function name="ap/airspeed-cmd-mps">
      <function>
        <min> <property> ap/airspeed-max-mps </property>
          <max> <property> ap/airspeed-min-mps </property> <property> ap/airspeed-setpoint-mps </property> </max>
        </min>
      </function>
    </fcs_function>
    <fcs_function name="ap/airspeed-error-mps">
      <function> <difference> <property> ap/airspeed-cmd-mps </property> <property> ap/vt-mps </property> </difference> </function>
    </fcs_function>
    <fcs_function name="ap/airspeed-int-trigger">
      <function>
        <ifthen> <lt> <property> ap/engage </property> <value> 0.5 </value> </lt>
          <value> -1.0 </value>
          <ifthen>
            <or>
              <and> <ge> <property> ap/throttle-total-own-norm </property> <value> 0.999 </value> </ge>
                    <gt> <property> ap/airspeed-error-mps </property> <value> 0.0 </value> </gt> </and>
              <and> <le> <property> ap/throttle-total-own-norm </property> <value> 0.001 </value> </le>
                    <lt> <property> ap/airspeed-error-mps </property> <value> 0.0 </value> </lt> </and>
            </or>
            <value> 1.0 </value> <value> 0.0 </value>
          </ifthen>
        </ifthen>
      </function>
    </fcs_function>
    <pid name="ap/airspeed-int-norm">
      <input> ap/airspeed-error-mps </input>
      <kp> 0.0 </kp>
      <ki> ap/airspeed-ki </ki>
      <kd> 0.0 </kd>
      <trigger> ap/airspeed-int-trigger </trigger>
    </pid>
    <fcs_function name="ap/throttle-cmd-norm">
      <function>
        <product> <property> ap/engage </property>
          <sum>
            <product> <property> ap/airspeed-kp </property> <property> ap/airspeed-error-mps </property> </product>
            <property> ap/airspeed-int-norm </property>
          </sum>
        </product>
      </function>
    </fcs_function>
    <fcs_function name="ap/throttle-total-own-norm">
      <function>
        <min> <value> 1.0 </value> <max> <value> 0.0 </value>
          <sum> <property> fcs/throttle-cmd-norm </property> <property> ap/throttle-cmd-norm </property> </sum>
        </max> </min>
      </function>
    </fcs_function>
  </channel>

</system>
