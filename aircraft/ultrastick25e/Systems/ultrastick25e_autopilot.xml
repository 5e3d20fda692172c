<?xml version="1.0"?>
<!--
  Ultra Stick 25e autopilot: the inner loops of Figure 5 of Kownacki & Ambroziak (Sensors
  2022), same interface as aircraft/zagi/Systems/zagi_autopilot.xml. The outer (AAPF) loop
  writes only the three setpoints:
    aapf/heading-setpoint-deg   true heading, deg, any value (wrapped below)
    aapf/pitch-setpoint-deg     pitch attitude, deg
    aapf/airspeed-setpoint-mps  true airspeed, m/s
  Limits (paper, Section 5), overridable at run time:
    aapf/roll-limit-deg 30, aapf/pitch-limit-deg 15, aapf/airspeed-min-mps 10, aapf/airspeed-max-mps 20
  aapf/engage: 0 = outputs zero and integrators reset (used while trimming), 1 = engaged.

  Structure (successive loop closure, Beard & McLain ch. 6):
    heading error (wrapped, on the azimuth of the air-relative velocity)
      -> roll command, clipped to the roll limit, rate limited
      -> roll hold (PID on roll, damping on the Euler roll rate, roll-limit guard) -> ailerons
    sideslip (PI) and washed-out yaw rate -> rudder (turn coordinator + yaw damper), plus
      crossfeeds from the source's tables: rudder for the adverse yaw of the roll rate
      (Cn_p), the steady turn's yaw damping (Cn_r) and the yaw acceleration of turn entry;
      aileron for the rolling moments of sideslip and yaw rate (Cl_beta, Cl_r).
      Sideslip is measured: the source's airframe carries an air-data boom with alpha and
      beta vanes (ParamDef_UltraStick25e.m, AirData.beta sensor model).
    pitch setpoint clipped -> pitch hold (PID, damping on the Euler pitch rate, feed-forward
      of the lift the flight needs: turn compensation and the change of trim with airspeed)
      -> elevator
    airspeed setpoint clipped -> airspeed hold (PI) -> throttle (power fraction)
  Outputs are increments on the trimmed pilot commands (fcs/pitch-trim-cmd-norm,
  fcs/throttle-cmd-norm, fcs/aileron-cmd-norm), so engagement at trim is bumpless.
  Integrators: JSBSim pid components (kp = kd = 0) whose trigger freezes them while the
  surface/throttle they drive is saturated in the direction the error pushes
  (conditional-integration anti-windup) and resets them while aapf/engage = 0.

  PLANT at 15 m/s, sea level (source numbers of ultrastick25e.xml, mean of its 14 and
  16 m/s rows; qbar S = 42.63 N, qbar S b = 53.87 N m, qbar S c = 10.79 N m):
    roll:  phi'' = -a_phi1 phi' + a_phi2 da,
           a_phi1 = -qSb Clp b/(2V) / Ixx = 20.2 1/s (roll subsidence, tau 0.050 s),
           a_phi2 = qSb Clda / Ixx = 53.87 * 0.2184 / 0.04379 = 269 1/s^2
    pitch: theta'' = -a_th1 theta' - a_th2 theta + a_th3 de,
           a_th1 = -qSc Cmq c/(2V) / Iyy = 11.8 1/s, a_th2 = -qSc Cma / Iyy = 217 1/s^2,
           a_th3 = qSc Cmde / Iyy = -162 1/s^2
    yaw:   dutch roll omega ~ sqrt(qSb Cnb / Izz) = 5.3 rad/s, lightly damped (the full
           lateral model of the source's derivatives: 5.74 rad/s, zeta 0.18; roll mode
           -19 1/s; spiral +0.15 1/s, slightly unstable);
           rudder power N_dr = qSb Cndr / Izz = -23.8 1/s^2 per rad
    actuators: 50.3 rad/s lag, 2.618 rad/s rate limit, +-0.436 rad. The roll loop crosses
           over at 12.7 rad/s (4x below the servo pole), the pitch loop at 26 rad/s (2x below;
           its phase margin of 53 deg includes the servo's 27 deg there).
  Roll, pitch and rudder gains are scheduled with 1/qbar (aapf/qbar-ratio, 1 at 15 m/s);
  the heading gain with airspeed. The design numbers and the margins (linear analysis with
  the servo lag and one 120 Hz frame of delay) are at each gain.
-->
<system name="ultrastick25e_autopilot">

  <!-- setpoints, limits, engage -->
  <property value="0.0"> aapf/engage </property>
  <property value="0.0"> aapf/heading-setpoint-deg </property>
  <property value="0.0"> aapf/pitch-setpoint-deg </property>
  <property value="15.0"> aapf/airspeed-setpoint-mps </property>
  <property value="30.0"> aapf/roll-limit-deg </property>
  <property value="15.0"> aapf/pitch-limit-deg </property>
  <property value="10.0"> aapf/airspeed-min-mps </property>
  <property value="20.0"> aapf/airspeed-max-mps </property>

  <!-- GAINS. Margins: linear loops at 15 m/s with the 50.27 rad/s servo lag and one 120 Hz
       frame of delay, loop broken at the surface command (benchmarks/step_responses.py
       measures the nonlinear responses quoted in docs/aircraft.md).
       Heading: tau = 0.8 s, K_psi = Va/(g tau) = 1.9 at 15 m/s; crossover 1.25 rad/s,
         phase margin 81 deg, a factor of 13 below the roll loop's bandwidth. tau 0.7 s
         overshoots a 90 deg step by about 1 deg (the roll-out cannot follow faster).
       Roll: kp = 1.0 -> omega_n = sqrt(kp a_phi2) = 16.4 rad/s; kd = 0.05 s ->
         zeta = (a_phi1 + kd a_phi2)/(2 omega_n) = 1.0; ki = 0.5 1/s only trims out the
         propeller torque and asymmetries (frozen for |error| > 5 deg). Crossover 12.7 rad/s,
         phase margin 68 deg, gain margin 19.6 dB (at 73 rad/s). kp 1.2 / kd 0.02 is no
         faster on a 30 deg step (the command rate limit sets the pace) and kd 0.02 gives
         a 0.7 deg bank overshoot.
       Roll-command rate limit 2.0 rad/s (115 deg/s: 30 deg of bank in 0.26 s, below the
         airframe's 150 deg/s at half aileron and with the aileron within its 150 deg/s
         servo rate); 2.5 rad/s overshoots the bank limit by 10 deg at 10 m/s.
       Roll-limit guard 1.5 rad of aileron per rad beyond (limit - 1 deg); 3 made a 5 Hz
         limit cycle with the servo at the bank limit (local stiffness too close to the servo).
       Pitch: kp = 2.0 -> omega_n = sqrt(a_th2 + kp |a_th3|) = 23.3 rad/s; kd = 0.13 s ->
         zeta = (a_th1 + kd |a_th3|)/(2 omega_n) = 0.70; PD DC gain 324/541 = 0.60, lifted to
         1 by ki = 2.5 1/s and the lift feed-forward. Crossover 26 rad/s, phase margin 53 deg,
         gain margin 14.6 dB. kp 0.6 / kd 0.08 / ki 1: 1.6 deg overshoot on a 5 deg step and
         6.9 deg on a step to -15 deg (now 0.65 and 2.4); kp 3 overshoots 5 deg at 10 m/s.
       Airspeed: Va' = b dT - a Va, b = about 5.4 m/s^2 per unit power fraction at 15 m/s
         (240 W, propulsive efficiency about 0.6, 1.793 kg), a = 2 D/(m Va) = 0.19 1/s, and a
         propeller lag of about 0.15 s. PI kp = 0.5, ki = 0.4: crossover 2.6 rad/s, phase
         margin 56 deg.
       Yaw: the rudder's yaw damper (0.3 s on the washed-out yaw rate, washout 1 s) raises
         the dutch roll's damping from 0.18 (autopilot off, fitted to a rudder doublet) to
         about 0.75; sideslip feedback 0.5 rad/rad and its integral 0.5 1/s null the steady
         sideslip. Sideslip 1.0 / 1.0 stiffens the dutch roll to 6.8 rad/s and lowers the
         damping to 0.36, with larger rudder activity at 10 m/s. -->
  <property value="0.8"> aapf/heading-tau-s </property>
  <property value="2.0"> aapf/roll-cmd-rate-limit-radps </property>
  <property value="1.5"> aapf/roll-guard-gain </property>
  <property value="1.0"> aapf/roll-kp </property>
  <property value="0.05"> aapf/roll-kd-s </property>
  <property value="0.5"> aapf/roll-ki </property>
  <property value="2.0"> aapf/pitch-kp </property>
  <property value="0.13"> aapf/pitch-kd-s </property>
  <property value="2.5"> aapf/pitch-ki </property>
  <property value="0.5"> aapf/airspeed-kp </property>
  <property value="0.4"> aapf/airspeed-ki </property>
  <property value="0.3"> aapf/yaw-damper-gain-s </property>
  <property value="1.0"> aapf/yaw-damper-washout-s </property>
  <property value="0.5"> aapf/sideslip-to-rudder-gain </property>
  <property value="0.5"> aapf/sideslip-to-rudder-ki </property>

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
  </channel>

  <channel name="heading hold">
    <!-- Azimuth of the air-relative velocity (ground velocity minus total wind): equal to
         the true heading in unsideslipped flight, and it does not swing with the nose in a
         dutch-roll oscillation. -->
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
    <!-- coordinated-turn kinematics psi' = (g/Va) tan(phi) ~ (g/Va) phi; phi_c = K_psi e_psi
         gives a first-order heading loop of time constant tau = Va/(g K_psi), so
         K_psi = Va/(g tau), scheduled on Va. -->
    <fcs_function name="aapf/roll-cmd-raw-rad">
      <function>
        <product> <property> aapf/engage </property>
        <min> <property> aapf/roll-limit-rad </property>
          <max> <product> <value> -1.0 </value> <property> aapf/roll-limit-rad </property> </product>
            <product>
              <quotient>
                <max> <value> 5.0 </value> <property> aapf/vt-mps </property> </max>
                <product> <value> 9.80665 </value> <property> aapf/heading-tau-s </property> </product>
              </quotient>
              <property> aapf/heading-error-rad </property>
            </product>
          </max>
        </min>
        </product>
      </function>
    </fcs_function>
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
              <!-- large-signal transients (|error| > 5 deg) are left to the PD terms -->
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
         Cl_beta beta + Cl_r r b/(2V) (source tables over airspeed, ultrastick25e.xml):
           da_ff = -(Cl_beta/Cl_da) beta - (Cl_r/Cl_da) r b/(2V).
         The source's dihedral effect and Cl_r grow with CL (at 10 m/s Cl_beta = -0.122,
         Cl_r = 0.250): the sideslip of a turn entry and the turn's yaw rate would
         otherwise roll the aircraft past the command. -->
    <fcs_function name="aapf/aileron-ff-rad">
      <function>
        <sum>
          <product> <property> aero/beta-rad </property>
          <table>
            <independentVar lookup="row"> aapf/vt-mps </independentVar>
            <tableData>
                10    0.6000
                12    0.4043
                14    0.2946
                16    0.2256
                18    0.1789
                20    0.1457
                25    0.0950
                30    0.0676
                40    0.0404
            </tableData>
          </table>
          </product>
          <product> <property> aero/bi2vel </property> <property> velocities/r-aero-rad_sec </property>
          <table>
            <independentVar lookup="row"> aapf/vt-mps </independentVar>
            <tableData>
                10   -1.2332
                12   -0.8169
                14   -0.5904
                16   -0.4497
                18   -0.3552
                20   -0.2882
                25   -0.1863
                30   -0.1312
                40   -0.0765
            </tableData>
          </table>
          </product>
        </sum>
      </function>
    </fcs_function>
    <!-- Roll-limit guard (envelope protection): beyond 1 deg inside the roll limit, an
         extra aileron of aapf/roll-guard-gain rad per rad of excess opposes further bank. -->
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
      <!-- 0.4363 rad = full aileron (ultrastick25e.xml) -->
      <function> <product> <property> aapf/engage </property>
        <quotient> <property> aapf/aileron-cmd-rad </property> <value> 0.4363 </value> </quotient>
      </product> </function>
    </fcs_function>
  </channel>

  <channel name="yaw damper and turn coordinator">
    <!-- Yaw damper: rudder against the washed-out body yaw rate (the washout passes the
         dutch roll and blocks the steady turn rate, so it does not fight a turn).
         Turn coordinator: rudder against sideslip, proportional + integral, so that the
         steady sideslip in turns, climbs and with the propeller's torque goes to zero.
         Rudder + is trailing edge left (nose left), so: dr = k_r r_wo - k_b beta - k_bi int(beta). -->
    <fcs_function name="aapf/yaw-washout-c1">
      <function> <quotient> <value> 1.0 </value> <max> <value> 0.1 </value> <property> aapf/yaw-damper-washout-s </property> </max> </quotient> </function>
    </fcs_function>
    <washout_filter name="aapf/yaw-rate-washout-radps">
      <input> velocities/r-rad_sec </input>
      <c1> aapf/yaw-washout-c1 </c1>
    </washout_filter>
    <fcs_function name="aapf/sideslip-int-trigger">
      <function>
        <ifthen> <lt> <property> aapf/engage </property> <value> 0.5 </value> </lt>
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
    <pid name="aapf/sideslip-int-rad">
      <input> aero/beta-rad </input>
      <kp> 0.0 </kp>
      <ki> aapf/sideslip-to-rudder-ki </ki>
      <kd> 0.0 </kd>
      <trigger> aapf/sideslip-int-trigger </trigger>
    </pid>
    <!-- Crossfeeds (turn coordination by feed-forward): the rudder that cancels the yaw
         moments of the roll rate (Cn_p, adverse: -0.104 at 10 m/s, -0.041 at 15 m/s) and of
         the steady turn's yaw rate r_turn = (g/V) sin(phi) cos(theta) (Cn_r):
           dr_ff = -(Cn_p/Cn_dr) p b/(2V) - (Cn_r/Cn_dr) r_turn b/(2V)
         (source tables over airspeed). The damping of the dutch roll is left to the yaw
         damper: the crossfeed uses the kinematic turn rate, not the measured one. -->
    <fcs_function name="aapf/r-turn-rad_sec">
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
        <product> <property> aero/bi2vel </property>
          <sum>
            <product> <property> velocities/p-aero-rad_sec </property>
            <table>
            <independentVar lookup="row"> aapf/vt-mps </independentVar>
            <tableData>
                10   -1.9556
                12   -1.2547
                14   -0.8863
                16   -0.6587
                18   -0.5053
                20   -0.3971
                25   -0.2310
                30   -0.1407
                40   -0.0505
            </tableData>
          </table>
            </product>
            <product> <property> aapf/r-turn-rad_sec </property>
            <table>
            <independentVar lookup="row"> aapf/vt-mps </independentVar>
            <tableData>
                10   -1.6259
                12   -1.4080
                14   -1.3137
                16   -1.2654
                18   -1.2372
                20   -1.2215
                25   -1.2006
                30   -1.1926
                40   -1.1860
            </tableData>
          </table>
            </product>
          </sum>
        </product>
      </function>
    </fcs_function>
    <!-- Yaw-acceleration crossfeed: the turn rate r_turn must be spun up as the bank
         changes, r_turn' = (g/V) cos(phi) p, which takes a yaw moment Izz r_turn'; the
         rudder that gives it: dr = Izz r_turn' / (qbar S b Cn_dr),
         Izz/(S b) = 0.119344/(0.30937 * 1.26365) = 0.30528 kg/m (qbar in Pa). Without it the
         sideslip at turn entry and roll-out reaches 2.5 deg at 15 m/s. -->
    <fcs_function name="aapf/rudder-ff-accel-rad">
      <function>
        <quotient>
          <product> <value> 0.30528 </value>
            <quotient> <value> 9.80665 </value> <max> <value> 5.0 </value> <property> aapf/vt-mps </property> </max> </quotient>
            <cos> <property> attitude/phi-rad </property> </cos>
            <property> velocities/p-rad_sec </property>
          </product>
          <product> <max> <value> 5.0 </value> <product> <property> aero/qbar-psf </property> <value> 47.880259 </value> </product> </max>
            <table>
              <independentVar lookup="row"> aapf/vt-mps </independentVar>
              <tableData>
                  10   -0.05340
                  12   -0.05351
                  14   -0.05306
                  16   -0.05260
                  18   -0.05225
                  20   -0.05191
                  25   -0.05139
                  30   -0.05105
                  40   -0.05071
              </tableData>
            </table>
          </product>
        </quotient>
      </function>
    </fcs_function>
    <fcs_function name="aapf/rudder-cmd-rad">
      <function>
        <difference>
          <sum>
          <property> aapf/rudder-ff-rad </property>
          <property> aapf/rudder-ff-accel-rad </property>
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
      <function> <product> <property> aapf/engage </property>
        <quotient> <property> aapf/rudder-cmd-rad </property> <value> 0.4363 </value> </quotient>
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
    <!-- Lift feed-forward (turn compensation and trim change with airspeed), as in the
         Zagi's autopilot, with the source's derivatives at 15 m/s:
           Cma da + Cmde dde = -Cmq c/(2Va) q_turn
           CLa da + CLde dde = dCL - CLq c/(2Va) q_turn
         Cma -1.6827, Cmde -1.2556, Cmq -10.8365, CLa 3.8994, CLde 0.5244, CLq 7.9452;
         det = Cma CLde - Cmde CLa = 4.01379 gives
           dde = -0.41924 dCL - 7.19659 c/(2Va) q_turn   (rad, negative = nose up). -->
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
        <min> <value> 1.0 </value>
          <difference> <property> aapf/cl-level </property> <property> aapf/cl-trim </property> </difference>
        </min>
      </function>
    </fcs_function>
    <fcs_function name="aapf/elevator-ff-rad">
      <function>
        <sum>
          <product> <value> -0.41924 </value> <property> aapf/turn-dcl </property> </product>
          <product> <value> -7.19659 </value> <property> aero/ci2vel </property> <property> aapf/q-turn-rad_sec </property> </product>
        </sum>
      </function>
    </fcs_function>
    <fcs_function name="aapf/pitch-int-trigger">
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
      <!-- 0.4363 rad = full elevator (ultrastick25e.xml) -->
      <function> <product> <property> aapf/engage </property>
        <quotient> <property> aapf/elevator-cmd-rad </property> <value> 0.4363 </value> </quotient>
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
