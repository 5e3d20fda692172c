<?xml version="1.0"?>
<!--
  Zagi autopilot: the inner loops of Figure 5 of Kownacki & Ambroziak (Sensors 2022).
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
      -> roll hold (PID on roll, damping on the Euler roll rate, sideslip feed-forward,
         roll-limit guard) -> aileron (elevon differential)
    pitch setpoint clipped -> pitch hold (PID, damping on the Euler pitch rate,
      feed-forward of the lift the flight needs: turn compensation and the change of
      trim with airspeed) -> elevator (elevon collective)
    airspeed setpoint clipped -> airspeed hold (PI) -> throttle
  Why each extra: the Zagi's dutch roll is lightly damped (no fin, no rudder; Table E.1's
  yaw damping is small), so (1) the heading loop closes on the air-path azimuth, which
  barely moves in the dutch roll while the nose swings; (2) the bank command takes
  -k_beta beta to damp the sideslip through the turning of the velocity vector;
  (3) the roll command is rate limited and (4) the rolling moment of the sideslip swing
  is fed forward, so that the bank does not overshoot the command (and the roll limit)
  on turn entry; (5) damping acts on the Euler rates phidot and thetadot, which are
  zero in a steady pitched turn (body p and q are not: p = -psidot sin(theta),
  q = psidot sin(phi) cos(theta)), so the damping terms do not bias a steady turn.
  Autopilot outputs are increments on the trimmed pilot commands (fcs/pitch-trim-cmd-norm,
  fcs/throttle-cmd-norm, fcs/aileron-cmd-norm), so engagement at trim is bumpless.
  Integrators: JSBSim pid components (kp = kd = 0) whose trigger freezes them while
  the surface/throttle they drive is saturated in the direction the error pushes
  (conditional-integration anti-windup) and resets them while aapf/engage = 0.

  Gains: see the comment at each gain; the plant numbers are Beard's transfer-function
  coefficients (eqs. 5.25-5.29) evaluated with Table E.1 at Va = 15 m/s, sea level:
    roll:  phi'' = -a_phi1 phi' + a_phi2 da,   a_phi1 = 6.7 1/s, a_phi2 = 74 1/s^2
    pitch: theta'' = -a_th1 theta' - a_th2 theta + a_th3 de,
           a_th1 = 3.2 1/s, a_th2 = 116 1/s^2, a_th3 = -67 1/s^2
  Roll and pitch gains are scheduled with 1/qbar (aapf/qbar-ratio, 1 at 15 m/s) because
  a_phi2 and a_th3 scale with qbar; the heading gain is scheduled with airspeed.
-->
<system name="zagi_autopilot">

  <!-- setpoints, limits, engage -->
  <property value="0.0"> aapf/engage </property>
  <property value="0.0"> aapf/heading-setpoint-deg </property>
  <property value="0.0"> aapf/pitch-setpoint-deg </property>
  <property value="15.0"> aapf/airspeed-setpoint-mps </property>
  <property value="30.0"> aapf/roll-limit-deg </property>
  <property value="15.0"> aapf/pitch-limit-deg </property>
  <property value="10.0"> aapf/airspeed-min-mps </property>
  <property value="20.0"> aapf/airspeed-max-mps </property>

  <!-- Heading: coordinated-turn kinematics psi' = (g/Va) tan(phi) ~ (g/Va) phi; with
       phi_c = K_psi e_psi the closed loop is first order with time constant
       tau = Va/(g K_psi), so K_psi = Va/(g tau) (scheduled on Va). tau = 1.2 s keeps
       the heading loop a factor of about 8 slower than the roll loop (omega_phi about
       8.6 rad/s vs 1/tau = 0.83 rad/s), Beard's bandwidth separation of 5-10. -->
  <property value="1.2"> aapf/heading-tau-s </property>
  <!-- Roll: kp = da_max/e_phi_max = 0.52 rad / 0.52 rad (30 deg error gives full
       aileron) -> omega_n = sqrt(kp a_phi2) = 8.6 rad/s; kd from zeta = 0.9:
       kd = (2 zeta omega_n - a_phi1)/a_phi2 = 0.12 s. ki small (omega_n/30) only to
       trim out the propeller torque and asymmetries; it is frozen for |error| > 5 deg.
       Roll-command rate limit 0.8 rad/s (46 deg/s: 30 deg in 0.65 s, fast against the
       1.2 s heading time constant). Roll-limit guard: 3 rad of aileron per rad of bank
       beyond (limit - 1 deg). Stiffer roll gains (kp 2-3) were tried: they do not reduce
       the bank overshoot, which comes from the sideslip swing, not from the roll loop. -->
  <property value="0.8"> aapf/roll-cmd-rate-limit-radps </property>
  <!-- Sideslip-to-bank damping: phi_c -= k_beta beta. Banking turns the velocity vector
       (chi' = (g/Va) phi), so beta' = (g/Va) phi - r + ... gains a damping term
       (g/Va) k_beta = 0.65 1/s at 15 m/s with k_beta = 1: the dutch roll left by a 90 deg
       turn (about 4 deg of sideslip 6-8 s after the step with k_beta = 0) is down to
       0.7 deg. Cost: a steady heading offset beta_ss/K_psi below 0.4 deg. -->
  <property value="1.0"> aapf/sideslip-to-roll-gain </property>
  <property value="3.0"> aapf/roll-guard-gain </property>
  <property value="1.0"> aapf/roll-kp </property>
  <property value="0.12"> aapf/roll-kd-s </property>
  <property value="0.3"> aapf/roll-ki </property>
  <!-- Pitch: kp = 2.0 -> omega_n = sqrt(a_th2 + kp |a_th3|) = sqrt(116 + 134) = 15.8 rad/s;
       kd = 0.35 s -> zeta = (a_th1 + kd |a_th3|)/(2 omega_n) = 0.84.
       The DC gain of the PD loop, kp|a_th3|/(a_th2 + kp|a_th3|) = 0.54, is lifted to 1 by
       the integrator ki (corner ki/kp = 0.5 rad/s, well below omega_n) and by the
       elevator feed-forward of the lift the flight needs (aapf/turn-dcl). Tried: kp 1.5 /
       kd 0.26 (1-2 deg more settling time after large steps), ki 0.5 (slower), ki 1.5
       (more overshoot). Large nose-down steps (-15 deg from trim) overshoot 2.5-3 deg:
       the aircraft accelerates in the dive and the trim moves under the loop. -->
  <property value="2.0"> aapf/pitch-kp </property>
  <property value="0.35"> aapf/pitch-kd-s </property>
  <property value="1.0"> aapf/pitch-ki </property>
  <!-- Airspeed: Va' = b dT - a Va with b = dVa'/dthrottle = 4.5 m/s^2 (about 7 N per unit
       throttle at 15 m/s over 1.56 kg) and a = 0.25 1/s. PI with omega_n = 1.0 rad/s,
       zeta = 1: kp = (2 zeta omega_n - a)/b = 0.39, ki = omega_n^2/b = 0.22. -->
  <property value="0.39"> aapf/airspeed-kp </property>
  <property value="0.22"> aapf/airspeed-ki </property>

  <channel name="common">
    <fcs_function name="aapf/vt-mps">
      <function> <product> <property> velocities/vt-fps </property> <value> 0.3048 </value> </product> </function>
    </fcs_function>
    <!-- qbar at 15 m/s, sea level: 0.5 * 1.225 * 15^2 = 137.8 Pa = 2.878 psf -->
    <fcs_function name="aapf/qbar-ratio">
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
    <fcs_function name="aapf/reset-trigger">
      <!-- -1 resets the integrators while disengaged -->
      <function> <ifthen> <lt> <property> aapf/engage </property> <value> 0.5 </value> </lt>
        <value> -1.0 </value> <value> 0.0 </value> </ifthen> </function>
    </fcs_function>
  </channel>

  <channel name="heading hold">
    <!-- Azimuth of the air-relative velocity (ground velocity minus total wind), the
         "air-path heading". In steady unsideslipped flight it equals the true heading;
         in the Zagi's lightly damped dutch roll the nose swings while this azimuth
         barely moves, so the heading loop closes on it and does not excite the dutch roll. -->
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
    <fcs_function name="aapf/roll-cmd-raw-rad">
      <function>
        <product> <property> aapf/engage </property>
        <min> <property> aapf/roll-limit-rad </property>
          <max> <product> <value> -1.0 </value> <property> aapf/roll-limit-rad </property> </product>
            <sum>
            <product>
              <quotient>
                <max> <value> 5.0 </value> <property> aapf/vt-mps </property> </max>
                <product> <value> 9.80665 </value> <property> aapf/heading-tau-s </property> </product>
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
    <!-- Roll-command rate limit, 0.8 rad/s (46 deg/s: 30 deg of bank in 0.65 s). A step
         in roll command would otherwise overshoot the roll limit and, through the
         adverse yaw (Cnda, Cnp), kick the lightly damped dutch roll. -->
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
              <!-- large-signal transients (|error| > 5 deg) are left to the PD terms: the
                   integrator only trims out small steady errors (propeller torque) -->
              <gt> <abs> <property> aapf/roll-error-rad </property> </abs> <value> 0.0873 </value> </gt>
              <and> <ge> <property> fcs/aileron-total-norm </property> <value> 0.999 </value> </ge>
                    <gt> <property> aapf/roll-error-rad </property> <value> 0.0 </value> </gt> </and>
              <and> <le> <property> fcs/aileron-total-norm </property> <value> -0.999 </value> </le>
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
    <!-- Sideslip/yaw-rate feed-forward: the aileron that cancels the rolling moments
         Clb beta + Clr b/(2Va) r (Table E.1: Clb = -0.02854, Clr = 0.03066, Clda = 0.1682):
           da_ff = -(Clb beta + Clr bi2vel r) / Clda = 0.16968 beta - 0.18228 bi2vel r.
         On turn entry the lightly damped dutch roll swings beta by about 6 deg (the nose
         lags the turning velocity vector), whose Clb roll would push the bank past the
         command (and the roll limit) by 1-2 deg without this term. -->
    <fcs_function name="aapf/aileron-ff-rad">
      <function>
        <sum>
          <product> <value> 0.16968 </value> <property> aero/beta-rad </property> </product>
          <product> <value> -0.18228 </value> <property> aero/bi2vel </property> <property> velocities/r-aero-rad_sec </property> </product>
        </sum>
      </function>
    </fcs_function>
    <!-- Roll-limit guard (envelope protection): beyond 1 deg inside the roll limit,
         an extra aileron of aapf/roll-guard-gain rad per rad of excess opposes further bank.
         Inactive below (limit - 1 deg); with the command at the limit the bank settles
         about 0.25 deg inside it (kp and the guard share the last degree). -->
    <fcs_function name="aapf/roll-guard-rad">
      <function>
        <product> <value> -1.0 </value> <property> aapf/roll-guard-gain </property> <property> aapf/qbar-ratio </property>
          <sum>
            <max> <value> 0.0 </value>
              <difference> <property> attitude/phi-rad </property>
                <difference> <property> aapf/roll-limit-rad </property> <value> 0.01745 </value> </difference>
              </difference>
            </max>
            <min> <value> 0.0 </value>
              <sum> <property> attitude/phi-rad </property>
                <difference> <property> aapf/roll-limit-rad </property> <value> 0.01745 </value> </difference>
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
      <!-- 0.5236 rad = full aileron (zagi.xml) -->
      <function> <product> <property> aapf/engage </property>
        <quotient> <property> aapf/aileron-cmd-rad </property> <value> 0.5236 </value> </quotient>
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
    <!-- Lift feed-forward (turn compensation and trim change with airspeed). In level
         flight, possibly in a coordinated turn at bank phi, the lift coefficient needed
         is CL_level = W / (qbar S cos(phi)) and the body pitch rate is
         q_turn = (g/Va) tan(phi) sin(phi) cos(theta). With dCL = CL_level - CL_level at
         the trim, solving Beard's Cm = 0 and CL balance for the elevator increment:
           Cma da + Cmde dde = -Cmq c/(2Va) q_turn
           CLa da + CLde dde = dCL - CLq c/(2Va) q_turn
         det = Cma CLde - Cmde CLa = 0.98483 gives
           dde = -0.57624 dCL - 3.30701 c/(2Va) q_turn   (rad, negative = nose up).
         (The same solution gives the trim itself, de = -0.03031 - 0.57624 CL: -0.2774 rad
         at 15 m/s against JSBSim's trimmed -0.2765.) The pitch damping acts on thetadot,
         zero in a level turn. Bank used here is clipped to +-1.2 rad to keep 1/cos finite. -->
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
    <!-- Lift coefficient a level (possibly turning) flight needs now, W / (qbar S cos phi),
         and its value latched at the trim (while aapf/engage = 0). Their difference drives
         the elevator feed-forward below: the turn's extra lift, and the change of trim
         with airspeed (a dive from 10 to 16 m/s moves the trim elevon from -32 to -15 deg,
         far faster than the pitch integrator could follow). -->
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
      <!-- capped at +1.5 (CL about 2 at 10 m/s is beyond the stall anyway) -->
      <function>
        <min> <value> 1.5 </value>
          <difference> <property> aapf/cl-level </property> <property> aapf/cl-trim </property> </difference>
        </min>
      </function>
    </fcs_function>
    <fcs_function name="aapf/elevator-ff-rad">
      <function>
        <sum>
          <product> <value> -0.57624 </value> <property> aapf/turn-dcl </property> </product>
          <product> <value> -3.30701 </value> <property> aero/ci2vel </property> <property> aapf/q-turn-rad_sec </property> </product>
        </sum>
      </function>
    </fcs_function>
    <fcs_function name="aapf/pitch-int-trigger">
      <!-- elevator total -1 is full nose-up: freeze when it is there and more nose-up is asked -->
      <function>
        <ifthen> <lt> <property> aapf/engage </property> <value> 0.5 </value> </lt>
          <value> -1.0 </value>
          <ifthen>
            <or>
              <and> <le> <property> fcs/elevator-total-norm </property> <value> -0.999 </value> </le>
                    <gt> <property> aapf/pitch-error-rad </property> <value> 0.0 </value> </gt> </and>
              <and> <ge> <property> fcs/elevator-total-norm </property> <value> 0.999 </value> </ge>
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
      <!-- 0.7854 rad = full elevator (zagi.xml) -->
      <function> <product> <property> aapf/engage </property>
        <quotient> <property> aapf/elevator-cmd-rad </property> <value> 0.7854 </value> </quotient>
      </product> </function>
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
              <and> <ge> <property> fcs/throttle-total-norm </property> <value> 0.999 </value> </ge>
                    <gt> <property> aapf/airspeed-error-mps </property> <value> 0.0 </value> </gt> </and>
              <and> <le> <property> fcs/throttle-total-norm </property> <value> 0.001 </value> </le>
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
  </channel>

</system>
