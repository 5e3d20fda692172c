<?xml version="1.0"?>
<!--
  Ultra Stick 25e autopilot: the inner loops of Figure 5 of Kownacki & Ambroziak (Sensors
  2022), same interface as aircraft/zagi/Systems/zagi_autopilot.xml. The outer (AAPF) loop
  writes only the three setpoints:
    ap/heading-setpoint-deg   true heading, deg, any value (wrapped below)
    ap/pitch-setpoint-deg     pitch attitude, deg
    ap/airspeed-setpoint-mps  true airspeed, m/s
  Limits (paper, Section 5), overridable at run time:
    ap/roll-limit-deg 30, ap/pitch-limit-deg 15, ap/airspeed-min-mps 10, ap/airspeed-max-mps 20
  ap/engage: 0 = outputs zero and integrators reset (used while trimming), 1 = engaged.

  Structure (successive loop closure, Beard & McLain ch. 6):
    heading error (wrapped, on the azimuth of the air-relative velocity)
      -> roll command, clipped to the roll limit, rate limited
      -> roll hold (PID on roll, damping on the Euler roll rate, roll-limit guard) -> ailerons
    sideslip and washed-out yaw rate -> rudder (turn coordinator + yaw damper)
    pitch setpoint clipped -> pitch hold (PID, damping on the Euler pitch rate, feed-forward
      of the lift the flight needs: turn compensation and the change of trim with airspeed)
      -> elevator
    airspeed setpoint clipped -> airspeed hold (PI) -> throttle (power fraction)
  Outputs are increments on the trimmed pilot commands (fcs/pitch-trim-cmd-norm,
  fcs/throttle-cmd-norm, fcs/aileron-cmd-norm), so engagement at trim is bumpless.
  Integrators: JSBSim pid components (kp = kd = 0) whose trigger freezes them while the
  surface/throttle they drive is saturated in the direction the error pushes
  (conditional-integration anti-windup) and resets them while ap/engage = 0.

  PLANT at 15 m/s, sea level (source numbers of ultrastick25e.xml, mean of its 14 and
  16 m/s rows; qbar S = 42.63 N, qbar S b = 53.87 N m, qbar S c = 10.79 N m):
    roll:  phi'' = -a_phi1 phi' + a_phi2 da,
           a_phi1 = -qSb Clp b/(2V) / Ixx = 20.2 1/s (roll subsidence, tau 0.050 s),
           a_phi2 = qSb Clda / Ixx = 53.87 * 0.2184 / 0.04379 = 269 1/s^2
    pitch: theta'' = -a_th1 theta' - a_th2 theta + a_th3 de,
           a_th1 = -qSc Cmq c/(2V) / Iyy = 11.8 1/s, a_th2 = -qSc Cma / Iyy = 217 1/s^2,
           a_th3 = qSc Cmde / Iyy = -162 1/s^2
    yaw:   dutch roll omega ~ sqrt(qSb Cnb / Izz) = 5.3 rad/s, lightly damped;
           rudder power N_dr = qSb Cndr / Izz = -23.8 1/s^2 per rad
    actuators: 50.3 rad/s lag, 2.618 rad/s rate limit, +-0.436 rad (the loops are kept
           a factor of >= 3 below the 50 rad/s servo pole).
  Roll, pitch and rudder gains are scheduled with 1/qbar (ap/qbar-ratio, 1 at 15 m/s);
  the heading gain with airspeed. The design numbers and the margins (linear analysis with
  the servo lag and one 120 Hz frame of delay) are at each gain.
-->
<system name="ultrastick25e_autopilot">

  <!-- setpoints, limits, engage -->
  <property value="0.0"> ap/engage </property>
  <property value="0.0"> ap/heading-setpoint-deg </property>
  <property value="0.0"> ap/pitch-setpoint-deg </property>
  <property value="15.0"> ap/airspeed-setpoint-mps </property>
  <property value="30.0"> ap/roll-limit-deg </property>
  <property value="15.0"> ap/pitch-limit-deg </property>
  <property value="10.0"> ap/airspeed-min-mps </property>
  <property value="20.0"> ap/airspeed-max-mps </property>

  <!-- GAINS (design notes: GAIN-NOTES below are filled in from the analysis) -->
  <property value="0.7"> ap/heading-tau-s </property>
  <property value="1.5"> ap/roll-cmd-rate-limit-radps </property>
  <property value="3.0"> ap/roll-guard-gain </property>
  <property value="0.8"> ap/roll-kp </property>
  <property value="0.02"> ap/roll-kd-s </property>
  <property value="0.5"> ap/roll-ki </property>
  <property value="0.6"> ap/pitch-kp </property>
  <property value="0.08"> ap/pitch-kd-s </property>
  <property value="1.0"> ap/pitch-ki </property>
  <property value="0.5"> ap/airspeed-kp </property>
  <property value="0.4"> ap/airspeed-ki </property>
  <property value="0.2"> ap/yaw-damper-gain-s </property>
  <property value="1.0"> ap/yaw-damper-washout-s </property>
  <property value="1.0"> ap/sideslip-to-rudder-gain </property>
  <property value="1.0"> ap/sideslip-to-rudder-ki </property>

  <channel name="common">
    <fcs_function name="ap/vt-mps">
      <function> <product> <property> velocities/vt-fps </property> <value> 0.3048 </value> </product> </function>
    </fcs_function>
    <!-- qbar at 15 m/s, sea level: 0.5 * 1.225 * 15^2 = 137.8 Pa = 2.878 psf -->
    <fcs_function name="ap/qbar-ratio">
      <function>
        <min> <value> 4.0 </value>
          <max> <value> 0.25 </value>
            <quotient> <value> 2.878 </value>
              <max> <value> 0.1 </value> <property> aero/qbar-psf </property> </max>
            </quotient>
          </max>
        </min>
      </function>
    </fcs_function>
  </channel>

  <channel name="heading hold">
    <!-- Azimuth of the air-relative velocity (ground velocity minus total wind): equal to
         the true heading in unsideslipped flight, and it does not swing with the nose in a
         dutch-roll oscillation. -->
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
    <!-- coordinated-turn kinematics psi' = (g/Va) tan(phi) ~ (g/Va) phi; phi_c = K_psi e_psi
         gives a first-order heading loop of time constant tau = Va/(g K_psi), so
         K_psi = Va/(g tau), scheduled on Va. -->
    <fcs_function name="ap/roll-cmd-raw-rad">
      <function>
        <product> <property> ap/engage </property>
        <min> <property> ap/roll-limit-rad </property>
          <max> <product> <value> -1.0 </value> <property> ap/roll-limit-rad </property> </product>
            <product>
              <quotient>
                <max> <value> 5.0 </value> <property> ap/vt-mps </property> </max>
                <product> <value> 9.80665 </value> <property> ap/heading-tau-s </property> </product>
              </quotient>
              <property> ap/heading-error-rad </property>
            </product>
          </max>
        </min>
        </product>
      </function>
    </fcs_function>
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
              <!-- large-signal transients (|error| > 5 deg) are left to the PD terms -->
              <gt> <abs> <property> ap/roll-error-rad </property> </abs> <value> 0.0873 </value> </gt>
              <and> <ge> <property> fcs/aileron-total-norm </property> <value> 0.999 </value> </ge>
                    <gt> <property> ap/roll-error-rad </property> <value> 0.0 </value> </gt> </and>
              <and> <le> <property> fcs/aileron-total-norm </property> <value> -0.999 </value> </le>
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
    <!-- Roll-limit guard (envelope protection): beyond 1 deg inside the roll limit, an
         extra aileron of ap/roll-guard-gain rad per rad of excess opposes further bank. -->
    <fcs_function name="ap/roll-guard-rad">
      <function>
        <product> <value> -1.0 </value> <property> ap/roll-guard-gain </property> <property> ap/qbar-ratio </property>
          <sum>
            <max> <value> 0.0 </value>
              <difference> <property> attitude/phi-rad </property>
                <difference> <property> ap/roll-limit-rad </property> <value> 0.01745 </value> </difference>
              </difference>
            </max>
            <min> <value> 0.0 </value>
              <sum> <property> attitude/phi-rad </property>
                <difference> <property> ap/roll-limit-rad </property> <value> 0.01745 </value> </difference>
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
      <!-- 0.4363 rad = full aileron (ultrastick25e.xml) -->
      <function> <product> <property> ap/engage </property>
        <quotient> <property> ap/aileron-cmd-rad </property> <value> 0.4363 </value> </quotient>
      </product> </function>
    </fcs_function>
  </channel>

  <channel name="yaw damper and turn coordinator">
    <!-- Yaw damper: rudder against the washed-out body yaw rate (the washout passes the
         dutch roll and blocks the steady turn rate, so it does not fight a turn).
         Turn coordinator: rudder against sideslip, proportional + integral, so that the
         steady sideslip in turns, climbs and with the propeller's torque goes to zero.
         Rudder + is trailing edge left (nose left), so: dr = k_r r_wo - k_b beta - k_bi int(beta). -->
    <washout_filter name="ap/yaw-rate-washout-radps">
      <input> velocities/r-rad_sec </input>
      <c1> 1.0 </c1>
    </washout_filter>
    <fcs_function name="ap/sideslip-int-trigger">
      <function>
        <ifthen> <lt> <property> ap/engage </property> <value> 0.5 </value> </lt>
          <value> -1.0 </value>
          <ifthen>
            <or>
              <and> <ge> <property> fcs/rudder-total-norm </property> <value> 0.999 </value> </ge>
                    <lt> <property> aero/beta-rad </property> <value> 0.0 </value> </lt> </and>
              <and> <le> <property> fcs/rudder-total-norm </property> <value> -0.999 </value> </le>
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
    <fcs_function name="ap/rudder-cmd-rad">
      <function>
        <difference>
          <product> <property> ap/qbar-ratio </property>
            <difference>
              <product> <property> ap/yaw-damper-gain-s </property> <property> ap/yaw-rate-washout-radps </property> </product>
              <product> <property> ap/sideslip-to-rudder-gain </property> <property> aero/beta-rad </property> </product>
            </difference>
          </product>
          <property> ap/sideslip-int-rad </property>
        </difference>
      </function>
    </fcs_function>
    <fcs_function name="ap/rudder-cmd-norm">
      <function> <product> <property> ap/engage </property>
        <quotient> <property> ap/rudder-cmd-rad </property> <value> 0.4363 </value> </quotient>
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
    <!-- Lift feed-forward (turn compensation and trim change with airspeed), as in the
         Zagi's autopilot, with the source's derivatives at 15 m/s:
           Cma da + Cmde dde = -Cmq c/(2Va) q_turn
           CLa da + CLde dde = dCL - CLq c/(2Va) q_turn
         Cma -1.6827, Cmde -1.2556, Cmq -10.8365, CLa 3.8994, CLde 0.5244, CLq 7.9452;
         det = Cma CLde - Cmde CLa = 4.01379 gives
           dde = -0.41924 dCL - 7.19659 c/(2Va) q_turn   (rad, negative = nose up). -->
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
        <min> <value> 1.0 </value>
          <difference> <property> ap/cl-level </property> <property> ap/cl-trim </property> </difference>
        </min>
      </function>
    </fcs_function>
    <fcs_function name="ap/elevator-ff-rad">
      <function>
        <sum>
          <product> <value> -0.41924 </value> <property> ap/turn-dcl </property> </product>
          <product> <value> -7.19659 </value> <property> aero/ci2vel </property> <property> ap/q-turn-rad_sec </property> </product>
        </sum>
      </function>
    </fcs_function>
    <fcs_function name="ap/pitch-int-trigger">
      <function>
        <ifthen> <lt> <property> ap/engage </property> <value> 0.5 </value> </lt>
          <value> -1.0 </value>
          <ifthen>
            <or>
              <and> <le> <property> fcs/elevator-total-norm </property> <value> -0.999 </value> </le>
                    <gt> <property> ap/pitch-error-rad </property> <value> 0.0 </value> </gt> </and>
              <and> <ge> <property> fcs/elevator-total-norm </property> <value> 0.999 </value> </ge>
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
      <!-- 0.4363 rad = full elevator (ultrastick25e.xml) -->
      <function> <product> <property> ap/engage </property>
        <quotient> <property> ap/elevator-cmd-rad </property> <value> 0.4363 </value> </quotient>
      </product> </function>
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
              <and> <ge> <property> fcs/throttle-total-norm </property> <value> 0.999 </value> </ge>
                    <gt> <property> ap/airspeed-error-mps </property> <value> 0.0 </value> </gt> </and>
              <and> <le> <property> fcs/throttle-total-norm </property> <value> 0.001 </value> </le>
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
  </channel>

</system>
