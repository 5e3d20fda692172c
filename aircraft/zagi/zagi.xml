<?xml version="1.0"?>
<!--
  Zagi flying wing: a small electric UAV for the AAPF position-tracking harness.

  SOURCE of mass, inertia, geometry and every aerodynamic coefficient:
    R. W. Beard and T. W. McLain, "Small Unmanned Aircraft: Theory and Practice",
    Princeton University Press, 2012, Appendix E, Table E.1 ("Zagi flying wing").
    Force/moment model: Chapter 4, eqs. (4.6)-(4.15) (stability-axis lift and drag with
    the sigmoid stall blend of eqs. (4.9)-(4.10), induced drag of eq. (4.11)).
    Values (cross-checked against public transcriptions of Table E.1, e.g. the
    parameter files of Beard and McLain's mavsim):
      m 1.56 kg; Jx 0.1147, Jy 0.0576, Jz 0.1712, Jxz 0.0015 kg m^2;
      S 0.2589 m^2, b 1.4224 m, c 0.3302 m; S_prop 0.0314 m^2, k_motor 20, C_prop 1.0
      CL0 0.09167, Cm0 -0.02338, CLa 3.5016, Cma -0.5675, CLq 2.8932, Cmq -1.3990,
      CLde 0.2724, CDde 0.3045, Cmde -0.3254, e 0.9, M 50, alpha0 0.4712, CDp 0.0254
      CYb -0.07359, Clb -0.02854, Cnb 0.00040, Clp -0.3209, Cnp -0.01297,
      Clr 0.03066, Cnr -0.00434, Clda 0.1682, Cnda -0.00328
    (Cnb and Cnr are modified, with derivations, in note 1 below.)
    Coefficients Table E.1 lists as zero (CY0, Cl0, Cn0, CYp, CYr, CYda, CDq) are omitted.
    The linear-model CD0 0.01631 and CDa 0.2108 are not used: the nonlinear drag polar
    CD(alpha) = CDp + (CL0 + CLa alpha)^2 / (pi e AR) replaces them (Beard eq. 4.11).

  CHOICES AND DERIVATIONS (nothing below is invented without one):
  1. Cn_beta = +0.040, NOT the table's 0.00040. The sign of that entry differs between
     transcriptions; a weathercock-stable airframe needs Cn_beta > 0. Its magnitude is
     the real problem: with +0.00040 this model is directionally divergent. In our JSBSim
     runs (autopilot engaged, 90 deg heading step at 15 m/s, 30 deg bank) the sideslip
     passes 80 deg within 12 s and the aircraft departs, because the table's adverse yaw
     terms (Cnp = -0.01297, Cnda = -0.00328) are 30 and 8 times larger than it. A real
     Zagi turns cleanly thanks to its winglets, so we replace the magnitude with the
     standard fin estimate (DATCOM / Nelson, "Flight Stability and Automatic Control",
     sec. 2.6) for the two winglets:
       Cn_beta_v = a_v S_v l_v / (S b)
       S_v = 2 x 0.012 m^2 (two winglets about 0.15 m tall x 0.08 m mean chord; an
             assumed typical Zagi winglet size, not a measured one)
       l_v = 0.30 m (winglets at the tips, 0.71 m semispan at about 23 deg quarter-chord
             sweep, sit about 0.30 m behind the CG)
       a_v = 2.1 /rad (Helmbold lift slope 2 pi A / (2 + sqrt(A^2 + 4)) at an effective
             aspect ratio A = 1.5)
       Cn_beta_v = 2.1 * 0.024 * 0.30 / (0.2589 * 1.4224) = 0.041 -> +0.040.
     The same winglets damp yaw: Cnr_v = -2 a_v S_v l_v^2 / (S b^2)
       = -2 * 2.1 * 0.024 * 0.30^2 / (0.2589 * 1.4224^2) = -0.0173,
     which we ADD to the table's Cnr (-0.00434 + -0.0173 = -0.0216); without it the
     dutch roll (omega about 3.4 rad/s with Cn_beta = 0.040) has zeta about 0.03.
     Every other lateral coefficient keeps its Table E.1 value (CYb, Clb, Clr unchanged:
     conservative, the winglets' side force and roll terms are not added).
  2. Elevator drag. Beard's drag term CDde * de is odd in de. The Zagi trims with large
     trailing-edge-up elevons (de = -0.28 rad at 15 m/s), where CDde * de = -0.085 would
     be a thrust larger than the whole drag polar. A deflected surface adds drag in
     either direction, so we use CDde * |de| (Beard's slope, made even in de).
  3. Thrust. Beard's motor model with k_motor = 20 gives no thrust at Va = 20 m/s, so the
     aircraft could not trim at the top of the paper's envelope. We use a JSBSim electric
     motor (Engines/zagi_motor.xml, 200 W, sized for a full-throttle level speed of about
     24 m/s) turning a propeller (Engines/zagi_prop.xml) whose thrust coefficient is
     Beard's own law, T = 0.5 rho S_prop C_prop (Ve^2 - Va^2), with the exit speed Ve
     proportional to RPM instead of to throttle; derivations are in those files.
  4. Elevons. Table E.1 gives the model in terms of virtual elevator de and aileron da
     (rad, positive trailing edge down / right wing down). The FCS below mixes them into
     left/right elevons (left = de + da, right = de - da), limits each elevon to
     +-45 deg (the low-speed trim needs de = -32 deg at 10 m/s), runs them through servo
     actuators, and recovers de = (left + right)/2, da = (left - right)/2 for the
     aerodynamics, so elevon saturation is modelled.
  5. Side force is applied in JSBSim's wind axes (SIDE) with lift and drag; Beard applies
     it along body y. The difference is of order beta * CD, negligible here.
  6. Reference point: the aerodynamic reference point is placed at the CG, as Beard's
     moments are about the CG. Thrust acts along the body x axis through the CG line
     (Beard has no thrust moment); the propeller torque JSBSim adds is physical (about
     0.2 N m at full power, trimmed by the aileron); for its gyroscopic moment see note 9.
  7. Jxz: JSBSim puts <ixz> into the inertia tensor with a plus sign
     (FGMassBalance::Load: J13 = +ixz), while the standard tensor (Beard eq. 3.15-3.16)
     has J13 = -Jxz with Jxz the integral of x z dm; so <ixz> = -Jxz = -0.0015
     (JSBSim's own f16.xml does the same: Stevens and Lewis' Ixz = +982 is -982 there).
  8. Ground contacts (not from Beard: the Zagi has no gear): three stiff bogeys (nose and
     both wingtips) so the model can rest on the ground; the harness always starts
     airborne.
  9. Propeller gyroscopic correction. The propeller's inertia is 5e-4 kg m^2 for a numerical
     reason (Engines/zagi_prop.xml: JSBSim's trim marches the RPM with a 0.5 s step), five
     times the physical 1e-4. JSBSim applies the gyroscopic moment PQR x H of that inertia,
     H = (Ixx omega, 0, 0) along body x (sense +1): pitch r H, yaw -q H. Five times too
     large, it made left and right turns differ (the overshoot flipped side with the
     propeller's sense). Two moment terms in the aerodynamics cancel the excess 4/5:
       pitch -0.8 Ixx omega r, yaw +0.8 Ixx omega q, with
       0.8 Ixx (2 pi/60) = 0.8 * 3.6878e-4 slug ft^2 * 0.10472 = 3.0897e-5 lbf ft s^2 per rpm,
     leaving the physical 1e-4 kg m^2 gyroscopic coupling (the propeller torque, which does
     not depend on the inertia, is left as JSBSim computes it).
-->
<fdm_config name="zagi" version="2.0" release="BETA"
            xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
            xsi:noNamespaceSchemaLocation="http://jsbsim.sourceforge.net/JSBSim.xsd">

  <fileheader>
    <author> aapf-pid-harness project </author>
    <filecreationdate> 2026-12-14 </filecreationdate>
    <version> 1.0 </version>
    <description> Zagi flying wing, Beard and McLain (2012) Appendix E Table E.1 </description>
    <reference refID="Beard2012" author="R. W. Beard and T. W. McLain"
               title="Small Unmanned Aircraft: Theory and Practice, App. E, Table E.1"
               date="2012"/>
  </fileheader>

  <metrics>
    <wingarea unit="M2"> 0.2589 </wingarea>
    <wingspan unit="M"> 1.4224 </wingspan>
    <chord unit="M"> 0.3302 </chord>
    <htailarea unit="M2"> 0.0 </htailarea>
    <htailarm unit="M"> 0.0 </htailarm>
    <vtailarea unit="M2"> 0.0 </vtailarea>
    <vtailarm unit="M"> 0.0 </vtailarm>
    <!-- structural frame: x aft from the nose, y right, z up (metres) -->
    <location name="AERORP" unit="M"> <x> 0.25 </x> <y> 0.0 </y> <z> 0.0 </z> </location>
    <location name="EYEPOINT" unit="M"> <x> 0.10 </x> <y> 0.0 </y> <z> 0.03 </z> </location>
    <location name="VRP" unit="M"> <x> 0.25 </x> <y> 0.0 </y> <z> 0.0 </z> </location>
  </metrics>

  <mass_balance>
    <ixx unit="KG*M2"> 0.1147 </ixx>
    <iyy unit="KG*M2"> 0.0576 </iyy>
    <izz unit="KG*M2"> 0.1712 </izz>
    <ixz unit="KG*M2"> -0.0015 </ixz>
    <emptywt unit="KG"> 1.56 </emptywt>
    <location name="CG" unit="M"> <x> 0.25 </x> <y> 0.0 </y> <z> 0.0 </z> </location>
  </mass_balance>

  <ground_reactions>
    <!-- 3 contacts; static deflection about 5 mm under the 15.3 N weight -->
    <contact type="BOGEY" name="NOSE">
      <location unit="M"> <x> 0.02 </x> <y> 0.0 </y> <z> -0.05 </z> </location>
      <static_friction> 0.8 </static_friction>
      <dynamic_friction> 0.5 </dynamic_friction>
      <rolling_friction> 0.05 </rolling_friction>
      <spring_coeff unit="N/M"> 1500 </spring_coeff>
      <damping_coeff unit="N/M/SEC"> 60 </damping_coeff>
      <max_steer unit="DEG"> 0 </max_steer>
      <brake_group> NONE </brake_group>
      <retractable> 0 </retractable>
    </contact>
    <contact type="BOGEY" name="LEFT_TIP">
      <location unit="M"> <x> 0.45 </x> <y> -0.65 </y> <z> -0.05 </z> </location>
      <static_friction> 0.8 </static_friction>
      <dynamic_friction> 0.5 </dynamic_friction>
      <rolling_friction> 0.05 </rolling_friction>
      <spring_coeff unit="N/M"> 1500 </spring_coeff>
      <damping_coeff unit="N/M/SEC"> 60 </damping_coeff>
      <max_steer unit="DEG"> 0 </max_steer>
      <brake_group> NONE </brake_group>
      <retractable> 0 </retractable>
    </contact>
    <contact type="BOGEY" name="RIGHT_TIP">
      <location unit="M"> <x> 0.45 </x> <y> 0.65 </y> <z> -0.05 </z> </location>
      <static_friction> 0.8 </static_friction>
      <dynamic_friction> 0.5 </dynamic_friction>
      <rolling_friction> 0.05 </rolling_friction>
      <spring_coeff unit="N/M"> 1500 </spring_coeff>
      <damping_coeff unit="N/M/SEC"> 60 </damping_coeff>
      <max_steer unit="DEG"> 0 </max_steer>
      <brake_group> NONE </brake_group>
      <retractable> 0 </retractable>
    </contact>
  </ground_reactions>

  <propulsion>
    <engine file="zagi_motor">
      <thruster file="zagi_prop">
        <sense> 1 </sense>
        <!-- pusher at the trailing edge, on the CG line -->
        <location unit="M"> <x> 0.45 </x> <y> 0.0 </y> <z> 0.0 </z> </location>
        <orient unit="DEG"> <roll> 0 </roll> <pitch> 0 </pitch> <yaw> 0 </yaw> </orient>
      </thruster>
    </engine>
  </propulsion>

  <!-- Autopilot channels (heading, pitch, airspeed holds): Systems/zagi_autopilot.xml -->
  <system file="zagi_autopilot"/>

  <flight_control name="zagi_fcs">
    <!--
      Pilot/trim inputs (JSBSim's standard fcs/*-cmd-norm, written by the trim routine)
      plus the autopilot outputs (aapf/*-cmd-norm, zero when aapf/engage = 0).
      Normalised elevator 1.0 = 45 deg (0.7854 rad) trailing edge down (nose down);
      normalised aileron 1.0 = 30 deg (0.5236 rad) differential, right wing down.
    -->
    <channel name="pitch">
      <summer name="fcs/elevator-total-norm">
        <input> fcs/elevator-cmd-norm </input>
        <input> fcs/pitch-trim-cmd-norm </input>
        <input> aapf/elevator-cmd-norm </input>
        <clipto> <min> -1.0 </min> <max> 1.0 </max> </clipto>
      </summer>
      <pure_gain name="fcs/elevator-mix-cmd-rad">
        <input> fcs/elevator-total-norm </input>
        <gain> 0.7854 </gain>
      </pure_gain>
    </channel>

    <channel name="roll">
      <summer name="fcs/aileron-total-norm">
        <input> fcs/aileron-cmd-norm </input>
        <input> aapf/aileron-cmd-norm </input>
        <clipto> <min> -1.0 </min> <max> 1.0 </max> </clipto>
      </summer>
      <pure_gain name="fcs/aileron-mix-cmd-rad">
        <input> fcs/aileron-total-norm </input>
        <gain> 0.5236 </gain>
      </pure_gain>
    </channel>

    <channel name="elevons">
      <summer name="fcs/elevon-left-cmd-rad">
        <input> fcs/elevator-mix-cmd-rad </input>
        <input> fcs/aileron-mix-cmd-rad </input>
        <clipto> <min> -0.7854 </min> <max> 0.7854 </max> </clipto>
      </summer>
      <summer name="fcs/elevon-right-cmd-rad">
        <input> fcs/elevator-mix-cmd-rad </input>
        <input> -fcs/aileron-mix-cmd-rad </input>
        <clipto> <min> -0.7854 </min> <max> 0.7854 </max> </clipto>
      </summer>
      <!-- Servos: rate limit 10.5 rad/s (a 0.10 s/60 deg hobby servo), first-order lag
           of 30 rad/s (33 ms) for the linkage and servo loop. -->
      <actuator name="fcs/elevon-left-pos-rad">
        <input> fcs/elevon-left-cmd-rad </input>
        <lag> 30.0 </lag>
        <rate_limit> 10.5 </rate_limit>
        <clipto> <min> -0.7854 </min> <max> 0.7854 </max> </clipto>
      </actuator>
      <actuator name="fcs/elevon-right-pos-rad">
        <input> fcs/elevon-right-cmd-rad </input>
        <lag> 30.0 </lag>
        <rate_limit> 10.5 </rate_limit>
        <clipto> <min> -0.7854 </min> <max> 0.7854 </max> </clipto>
      </actuator>
      <!-- Virtual surfaces seen by the aerodynamics (Beard's de, da) -->
      <fcs_function name="fcs/elevator-pos-rad">
        <function>
          <product> <value> 0.5 </value>
            <sum> <property> fcs/elevon-left-pos-rad </property>
                  <property> fcs/elevon-right-pos-rad </property> </sum>
          </product>
        </function>
      </fcs_function>
      <fcs_function name="fcs/effective-aileron-pos-rad">
        <function>
          <product> <value> 0.5 </value>
            <difference> <property> fcs/elevon-left-pos-rad </property>
                         <property> fcs/elevon-right-pos-rad </property> </difference>
          </product>
        </function>
      </fcs_function>
    </channel>

    <channel name="throttle">
      <!-- Own property for the total, because JSBSim resets fcs/throttle-pos-norm to
           fcs/throttle-cmd-norm at the start of every FCS pass (the autopilot's
           anti-windup logic must see the previous frame's total). -->
      <summer name="fcs/throttle-total-norm">
        <input> fcs/throttle-cmd-norm </input>
        <input> aapf/throttle-cmd-norm </input>
        <clipto> <min> 0.0 </min> <max> 1.0 </max> </clipto>
        <output> fcs/throttle-pos-norm </output>
      </summer>
    </channel>
  </flight_control>

  <aerodynamics>
    <alphalimits unit="RAD"> <min> -0.30 </min> <max> 0.47 </max> </alphalimits>

    <!-- Beard eq. (4.10): sigmoid blending the linear and flat-plate lift,
         sigma = (1 + e^(-M(a-a0)) + e^(M(a+a0))) / ((1 + e^(-M(a-a0))) (1 + e^(M(a+a0)))),
         M = 50, a0 = 0.4712 rad -->
    <function name="aero/zagi/sigma">
      <quotient>
        <sum>
          <value> 1.0 </value>
          <exp> <product> <value> -50.0 </value>
            <difference> <property> aero/alpha-rad </property> <value> 0.4712 </value> </difference>
          </product> </exp>
          <exp> <product> <value> 50.0 </value>
            <sum> <property> aero/alpha-rad </property> <value> 0.4712 </value> </sum>
          </product> </exp>
        </sum>
        <product>
          <sum> <value> 1.0 </value>
            <exp> <product> <value> -50.0 </value>
              <difference> <property> aero/alpha-rad </property> <value> 0.4712 </value> </difference>
            </product> </exp>
          </sum>
          <sum> <value> 1.0 </value>
            <exp> <product> <value> 50.0 </value>
              <sum> <property> aero/alpha-rad </property> <value> 0.4712 </value> </sum>
            </product> </exp>
          </sum>
        </product>
      </quotient>
    </function>

    <!-- linear lift CL0 + CLa alpha -->
    <function name="aero/zagi/CL-linear">
      <sum> <value> 0.09167 </value>
        <product> <value> 3.5016 </value> <property> aero/alpha-rad </property> </product>
      </sum>
    </function>

    <!-- Beard eq. (4.9): CL(alpha) = (1-sigma)(CL0 + CLa alpha)
                                     + sigma 2 sign(alpha) sin^2(alpha) cos(alpha) -->
    <function name="aero/zagi/CL-alpha">
      <sum>
        <product>
          <difference> <value> 1.0 </value> <property> aero/zagi/sigma </property> </difference>
          <property> aero/zagi/CL-linear </property>
        </product>
        <product>
          <property> aero/zagi/sigma </property>
          <value> 2.0 </value>
          <sign> <property> aero/alpha-rad </property> </sign>
          <sin> <property> aero/alpha-rad </property> </sin>
          <sin> <property> aero/alpha-rad </property> </sin>
          <cos> <property> aero/alpha-rad </property> </cos>
        </product>
      </sum>
    </function>

    <axis name="LIFT">
      <function name="aero/force/lift-alpha">
        <description> CL(alpha), Beard eq. (4.9) </description>
        <product>
          <property> aero/qbar-psf </property>
          <property> metrics/Sw-sqft </property>
          <property> aero/zagi/CL-alpha </property>
        </product>
      </function>
      <function name="aero/force/lift-q">
        <description> CLq c/(2Va) q </description>
        <product>
          <property> aero/qbar-psf </property>
          <property> metrics/Sw-sqft </property>
          <value> 2.8932 </value>
          <property> aero/ci2vel </property>
          <property> velocities/q-aero-rad_sec </property>
        </product>
      </function>
      <function name="aero/force/lift-de">
        <description> CLde de </description>
        <product>
          <property> aero/qbar-psf </property>
          <property> metrics/Sw-sqft </property>
          <value> 0.2724 </value>
          <property> fcs/elevator-pos-rad </property>
        </product>
      </function>
    </axis>

    <axis name="DRAG">
      <function name="aero/force/drag-polar">
        <description> CDp + (CL0 + CLa alpha)^2/(pi e AR), Beard eq. (4.11);
                      pi e AR = pi 0.9 (1.4224^2/0.2589) = 22.096 </description>
        <product>
          <property> aero/qbar-psf </property>
          <property> metrics/Sw-sqft </property>
          <sum>
            <value> 0.0254 </value>
            <quotient>
              <pow> <property> aero/zagi/CL-linear </property> <value> 2.0 </value> </pow>
              <value> 22.096 </value>
            </quotient>
          </sum>
        </product>
      </function>
      <function name="aero/force/drag-de">
        <description> CDde |de| (see header note 2) </description>
        <product>
          <property> aero/qbar-psf </property>
          <property> metrics/Sw-sqft </property>
          <value> 0.3045 </value>
          <abs> <property> fcs/elevator-pos-rad </property> </abs>
        </product>
      </function>
    </axis>

    <axis name="SIDE">
      <function name="aero/force/side-beta">
        <description> CYb beta </description>
        <product>
          <property> aero/qbar-psf </property>
          <property> metrics/Sw-sqft </property>
          <value> -0.07359 </value>
          <property> aero/beta-rad </property>
        </product>
      </function>
    </axis>

    <axis name="ROLL">
      <function name="aero/moment/roll-beta">
        <description> Clb beta </description>
        <product>
          <property> aero/qbar-psf </property> <property> metrics/Sw-sqft </property>
          <property> metrics/bw-ft </property>
          <value> -0.02854 </value> <property> aero/beta-rad </property>
        </product>
      </function>
      <function name="aero/moment/roll-p">
        <description> Clp b/(2Va) p </description>
        <product>
          <property> aero/qbar-psf </property> <property> metrics/Sw-sqft </property>
          <property> metrics/bw-ft </property>
          <value> -0.3209 </value> <property> aero/bi2vel </property>
          <property> velocities/p-aero-rad_sec </property>
        </product>
      </function>
      <function name="aero/moment/roll-r">
        <description> Clr b/(2Va) r </description>
        <product>
          <property> aero/qbar-psf </property> <property> metrics/Sw-sqft </property>
          <property> metrics/bw-ft </property>
          <value> 0.03066 </value> <property> aero/bi2vel </property>
          <property> velocities/r-aero-rad_sec </property>
        </product>
      </function>
      <function name="aero/moment/roll-da">
        <description> Clda da </description>
        <product>
          <property> aero/qbar-psf </property> <property> metrics/Sw-sqft </property>
          <property> metrics/bw-ft </property>
          <value> 0.1682 </value> <property> fcs/effective-aileron-pos-rad </property>
        </product>
      </function>
    </axis>

    <axis name="PITCH">
      <function name="aero/moment/pitch-0">
        <description> Cm0 </description>
        <product>
          <property> aero/qbar-psf </property> <property> metrics/Sw-sqft </property>
          <property> metrics/cbarw-ft </property>
          <value> -0.02338 </value>
        </product>
      </function>
      <function name="aero/moment/pitch-alpha">
        <description> Cma alpha </description>
        <product>
          <property> aero/qbar-psf </property> <property> metrics/Sw-sqft </property>
          <property> metrics/cbarw-ft </property>
          <value> -0.5675 </value> <property> aero/alpha-rad </property>
        </product>
      </function>
      <function name="aero/moment/pitch-q">
        <description> Cmq c/(2Va) q </description>
        <product>
          <property> aero/qbar-psf </property> <property> metrics/Sw-sqft </property>
          <property> metrics/cbarw-ft </property>
          <value> -1.3990 </value> <property> aero/ci2vel </property>
          <property> velocities/q-aero-rad_sec </property>
        </product>
      </function>
      <function name="aero/moment/pitch-gyro-correction">
        <description> cancels 4/5 of the propeller's gyroscopic pitch moment r H (header note 9) </description>
        <product>
          <value> -3.0897e-5 </value>
          <property> propulsion/engine/propeller-rpm </property>
          <property> velocities/r-rad_sec </property>
        </product>
      </function>
      <function name="aero/moment/pitch-de">
        <description> Cmde de </description>
        <product>
          <property> aero/qbar-psf </property> <property> metrics/Sw-sqft </property>
          <property> metrics/cbarw-ft </property>
          <value> -0.3254 </value> <property> fcs/elevator-pos-rad </property>
        </product>
      </function>
    </axis>

    <axis name="YAW">
      <function name="aero/moment/yaw-beta">
        <description> Cnb beta (value and sign: header note 1, replaces Table E.1 0.00040) </description>
        <product>
          <property> aero/qbar-psf </property> <property> metrics/Sw-sqft </property>
          <property> metrics/bw-ft </property>
          <value> 0.040 </value> <property> aero/beta-rad </property>
        </product>
      </function>
      <function name="aero/moment/yaw-p">
        <description> Cnp b/(2Va) p </description>
        <product>
          <property> aero/qbar-psf </property> <property> metrics/Sw-sqft </property>
          <property> metrics/bw-ft </property>
          <value> -0.01297 </value> <property> aero/bi2vel </property>
          <property> velocities/p-aero-rad_sec </property>
        </product>
      </function>
      <function name="aero/moment/yaw-r">
        <description> Cnr b/(2Va) r: Table E.1 -0.00434 plus winglets -0.0173 (header note 1) </description>
        <product>
          <property> aero/qbar-psf </property> <property> metrics/Sw-sqft </property>
          <property> metrics/bw-ft </property>
          <value> -0.0216 </value> <property> aero/bi2vel </property>
          <property> velocities/r-aero-rad_sec </property>
        </product>
      </function>
      <function name="aero/moment/yaw-gyro-correction">
        <description> cancels 4/5 of the propeller's gyroscopic yaw moment -q H (header note 9) </description>
        <product>
          <value> 3.0897e-5 </value>
          <property> propulsion/engine/propeller-rpm </property>
          <property> velocities/q-rad_sec </property>
        </product>
      </function>
      <function name="aero/moment/yaw-da">
        <description> Cnda da </description>
        <product>
          <property> aero/qbar-psf </property> <property> metrics/Sw-sqft </property>
          <property> metrics/bw-ft </property>
          <value> -0.00328 </value> <property> fcs/effective-aileron-pos-rad </property>
        </product>
      </function>
    </axis>
  </aerodynamics>

</fdm_config>
