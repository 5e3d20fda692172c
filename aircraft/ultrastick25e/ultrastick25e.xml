<?xml version="1.0"?>
<!--
  Ultra Stick 25e: a small electric conventional (aileron, elevator, rudder) UAV for the
  AAPF position-tracking harness.

  SOURCES
  [1] University of Minnesota UAV Laboratory, OpenFlight simulation, repository
      UASLab/OpenFlight, file Simulation/Config/UltraStick25e/ParamDef_UltraStick25e.m
      ("AVL Model" mass properties, AVL vortex-lattice aerodynamic tables, APC 12x6E /
      E-flite Power 25 wind-tunnel propulsion data of Jan 2011, actuator models).
  [2] A. Dorobantu, A. Murch, B. Mettler, G. Balas, "System Identification for Small,
      Low-Cost, Fixed-Wing Unmanned Aircraft", Journal of Aircraft 50(4), 2013 (the
      flight-test identification of this airframe that the lab's models are checked against).
  Every number below is from [1] unless a note derives it. The source numbers are
  transcribed in tools/source_data.py; tools/make_aero.py writes the aerodynamic tables
  (the GENERATED block) and the propeller tables from them.

  DATA [1]
    mass 1.793 kg ("AVL Model"; the three flight airframes weigh 1.865-1.959 kg)
    Ixx 0.0437912, Iyy 0.08381, Izz 0.119344, Ixz -0.000241577 kg m^2
    S 0.3093671 m^2, b 1.26365 m, c 0.2530602 m (AR 5.16)
    CG (0.222417, 0, 0.027171) m, aerodynamic reference point (0.222418, 0, 0.027170) m,
    propeller hub (-0.075, 0, 0) m, all in AVL's geometry frame (x aft, y right, z up),
    which is JSBSim's structural frame, so they are used as they are.
    Aerodynamics: for each coefficient C in (CL, CD, CY, Cl, Cm, Cn) the source tabulates
    a linearisation at each of 9 airspeeds (10, 12, 14, 16, 18, 20, 25, 30, 40 m/s, trimmed
    level, so each row has its own trim alpha and elevator) and 5 sideslips (-10..10 deg):
      C = C_zero + C_alpha alpha + C_beta beta + C_p p_hat + C_q q_hat + C_r r_hat
          + C_de de + C_daL daL + C_daR daR + C_dr dr   (+ flaps, zero here)
    with C_zero = C_tot - sum(derivative x trim value) and, for drag,
      CD = 0.0434 + (CL - CL_minD)^2 / (pi AR osw) + CD_de de + CD_daL daL + CD_daR daR.
    Forces are given in stability axes, moments in body axes about the reference point.
    This file implements exactly that model, with the derivatives as JSBSim tables over
    true airspeed (aero/ultrastick/vt-mps, the source's row variable) and the sideslip
    terms as tables over airspeed and sideslip (the source's columns).

  CHOICES AND DERIVATIONS
  1. Sideslip. The sideslip derivatives C_beta are tabulated by the source at all five
     sideslip columns; the sideslip term is their integral over beta (trapezoidal, exact for
     a piecewise-linear C_beta), a table over (V, beta), so its local slope is the source's
     C_beta at every tabulated beta and the even terms come out right (CL_beta and Cm_beta
     are odd in beta in the source: CL falls and Cm rises as beta^2). Beyond +-10 deg the
     term continues with the end slope to +-20 deg and is held beyond that.
     Every other derivative is taken from the beta = 0 column (the symmetric-flight
     linearisation). Over +-10 deg of sideslip the source's columns move them by about 5 %
     at most (e.g. Clp -0.3883 at beta 0, -0.3818 at 10 deg, 14 m/s; Cl_da 0.2029 at 0,
     0.1954 at 10 deg, 10 m/s), the exception being CY_r at 10-12 m/s (0.016 at +-10 deg
     against 0.025 at 0, 10 m/s: a side-force difference of about 0.005 N at the yaw rates
     flown). The derivatives that are
     antisymmetric in beta (CL_p, CL_r, CY_alpha, CY_q, Cl_alpha, Cl_q, Cn_alpha, Cn_q,
     Cm_p, Cm_r, CL_dr, Cm_dr, CY_de, Cl_de, Cn_de) are zero at beta = 0 (|x| < 3e-5) and
     are the second-order sideslip cross terms; they are omitted.
  2. The zero terms at beta = 0: CL_zero and Cm_zero are computed from the rows' trim
     values (tools/make_aero.py); CY_zero, Cl_zero, Cn_zero are below 1e-5 and set to 0
     (symmetric airframe). The rudder's trim deflection at beta = 0 (below 1e-4 rad) is
     taken as 0.
  3. Axes. The source gives lift, drag and side force in stability axes; JSBSim's
     LIFT/DRAG/SIDE are wind axes (stability axes turned by beta about z). Lift is the same;
     drag and side force differ by terms of order beta x CY and beta x CD, below 1 % of
     either at the sideslips the harness flies (|beta| < 3 deg).
  4. Range. The tables end at 10 and 40 m/s: below 10 m/s JSBSim holds the 10 m/s row.
     The source model is linear in alpha (AVL has no stall); so is this one. At 10 m/s the
     source trims at alpha 17.0 deg with the elevator at -23.4 deg of its 25 deg limit, so
     the bottom of the paper's 10-20 m/s envelope is at the edge of this airframe's
     pitch authority (see docs/aircraft.md for what this does to the 10 m/s steps).
  5. Thrust line. Along body x through the propeller hub (-0.075, 0, 0) m, i.e. 0.027 m
     below the CG (a nose-up moment of 0.027 m x thrust). The source also lists a thrust
     orientation [0 0 -3] deg without stating the axis order or sign convention; it is not
     modelled (if it were a 3 deg yaw, the yaw moment at cruise thrust would be about
     0.03 N m, Cn 6e-4, trimmed by 0.6 deg of rudder).
  6. Jxz: JSBSim puts <ixz> into the inertia tensor with a plus sign (J13 = +ixz), while
     the source's matrix has -Ixz off the diagonal (Ixz the product of inertia); so
     <ixz> = -Ixz = +0.000241577 kg m^2.
  7. Actuators [1]: every surface has a bandwidth of 8 Hz (a first-order lag of
     2 pi 8 = 50.27 rad/s), a rate limit of 150 deg/s (2.61799 rad/s) and position limits of
     +-25 deg (0.4363 rad). The ailerons are two servos (left and right), each with its
     own actuator; a normalised command of 1 is 25 deg for every surface. Throttle: the
     source's 0..1 limits, no lag (the propeller's inertia is the lag).
  8. Sign conventions (the source's, i.e. AVL's): elevator and each aileron positive
     trailing edge down (elevator + is nose down: Cm_de < 0); rudder positive trailing edge
     left (nose left: Cn_dr < 0). The roll command da > 0 (right wing down) deflects the
     left aileron down and the right one up: daL = +da, daR = -da, and the harness's
     fcs/effective-aileron-pos-rad = (daL - daR)/2. Cl_da = Cl_daL - Cl_daR = 0.218 /rad
     at 15 m/s (0.203 at 10, 0.221 at 20).
  9. fcs/elevon-left-pos-rad and fcs/elevon-right-pos-rad (names the harness catalogues
     for the Zagi's elevons) are the left and right aileron positions here.
  10. Ground contacts (not in the source): a taildragger's two main wheels and tail wheel,
     so the model can rest on the ground; the harness always starts airborne.
  11. Propeller inertia 3.0e-4 kg m^2, not the source's measured 1.2991e-4. JSBSim's trim
     finds the propeller's steady state by explicit time marching with a fixed 0.5 s step
     (FGPropulsion::GetSteadyState), which diverges for a light rotor: with 1.3e-4 and
     2.0e-4 kg m^2 the trim fails at 10, 15 and 20 m/s (the RPM ends at 0); 3.0e-4 trims
     all three (tried: 2e-4, 3e-4, 5e-4). Consequence: the RPM (thrust) time constant is
     about 2.3 times the physical one (about 0.15 s at cruise instead of 0.07 s). JSBSim
     would also apply 2.3 times the physical gyroscopic moment H = I omega along body x;
     two moment terms (aero/moment/ultrastick-pitch-gyro-correction, -yaw-) cancel the
     excess: pitch -k rpm r, yaw +k rpm q with
       k = (3.0e-4 - 1.2991e-4) kg m^2 / 1.35582 (slug ft^2 per kg m^2) x 2 pi/60
         = 1.3137e-5 lbf ft s^2 per rpm (tools/make_aero.py),
     leaving the source's measured 1.2991e-4 kg m^2 of gyroscopic coupling.
  12. Throttle is the fraction of the motor's 240.2 W shaft power (Engines/ultrastick25e_motor.xml).
-->
<fdm_config name="ultrastick25e" version="2.0" release="BETA"
            xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
            xsi:noNamespaceSchemaLocation="http://jsbsim.sourceforge.net/JSBSim.xsd">

  <fileheader>
    <author> aapf-pid-harness project </author>
    <filecreationdate> 2026-12-16 </filecreationdate>
    <version> 1.0 </version>
    <description> Ultra Stick 25e, UMN UAV Laboratory OpenFlight AVL model </description>
    <reference refID="OpenFlight" author="University of Minnesota UAV Laboratory"
               title="OpenFlight, Simulation/Config/UltraStick25e/ParamDef_UltraStick25e.m" date="2017"/>
    <reference refID="Dorobantu2013" author="A. Dorobantu, A. Murch, B. Mettler, G. Balas"
               title="System Identification for Small, Low-Cost, Fixed-Wing Unmanned Aircraft, J. Aircraft 50(4)"
               date="2013"/>
  </fileheader>

  <metrics>
    <wingarea unit="M2"> 0.3093671 </wingarea>
    <wingspan unit="M"> 1.26365 </wingspan>
    <chord unit="M"> 0.2530602 </chord>
    <htailarea unit="M2"> 0.0 </htailarea>
    <htailarm unit="M"> 0.0 </htailarm>
    <vtailarea unit="M2"> 0.0 </vtailarea>
    <vtailarm unit="M"> 0.0 </vtailarm>
    <!-- structural frame (= AVL geometry frame): x aft, y right, z up (metres) -->
    <location name="AERORP" unit="M"> <x> 0.22241764 </x> <y> 0.0 </y> <z> 0.02717038 </z> </location>
    <location name="EYEPOINT" unit="M"> <x> 0.05 </x> <y> 0.0 </y> <z> 0.08 </z> </location>
    <location name="VRP" unit="M"> <x> 0.222417132 </x> <y> 0.0 </y> <z> 0.027170888 </z> </location>
  </metrics>

  <mass_balance>
    <ixx unit="KG*M2"> 0.0437912 </ixx>
    <iyy unit="KG*M2"> 0.08381 </iyy>
    <izz unit="KG*M2"> 0.119344 </izz>
    <ixz unit="KG*M2"> 0.000241577 </ixz>
    <emptywt unit="KG"> 1.793 </emptywt>
    <location name="CG" unit="M"> <x> 0.222417132 </x> <y> 0.0 </y> <z> 0.027170888 </z> </location>
  </mass_balance>

  <ground_reactions>
    <!-- taildragger (note 10); static deflection about 1 cm under the 17.6 N weight -->
    <contact type="BOGEY" name="LEFT_MAIN">
      <location unit="M"> <x> 0.12 </x> <y> -0.17 </y> <z> -0.17 </z> </location>
      <static_friction> 0.8 </static_friction>
      <dynamic_friction> 0.5 </dynamic_friction>
      <rolling_friction> 0.05 </rolling_friction>
      <spring_coeff unit="N/M"> 1000 </spring_coeff>
      <damping_coeff unit="N/M/SEC"> 40 </damping_coeff>
      <max_steer unit="DEG"> 0 </max_steer>
      <brake_group> NONE </brake_group>
      <retractable> 0 </retractable>
    </contact>
    <contact type="BOGEY" name="RIGHT_MAIN">
      <location unit="M"> <x> 0.12 </x> <y> 0.17 </y> <z> -0.17 </z> </location>
      <static_friction> 0.8 </static_friction>
      <dynamic_friction> 0.5 </dynamic_friction>
      <rolling_friction> 0.05 </rolling_friction>
      <spring_coeff unit="N/M"> 1000 </spring_coeff>
      <damping_coeff unit="N/M/SEC"> 40 </damping_coeff>
      <max_steer unit="DEG"> 0 </max_steer>
      <brake_group> NONE </brake_group>
      <retractable> 0 </retractable>
    </contact>
    <contact type="BOGEY" name="TAIL">
      <location unit="M"> <x> 0.95 </x> <y> 0.0 </y> <z> -0.03 </z> </location>
      <static_friction> 0.8 </static_friction>
      <dynamic_friction> 0.5 </dynamic_friction>
      <rolling_friction> 0.05 </rolling_friction>
      <spring_coeff unit="N/M"> 500 </spring_coeff>
      <damping_coeff unit="N/M/SEC"> 20 </damping_coeff>
      <max_steer unit="DEG"> 0 </max_steer>
      <brake_group> NONE </brake_group>
      <retractable> 0 </retractable>
    </contact>
  </ground_reactions>

  <propulsion>
    <engine file="ultrastick25e_motor">
      <thruster file="ultrastick25e_prop">
        <sense> 1 </sense>
        <!-- tractor at the nose, thrust along body x (note 5) -->
        <location unit="M"> <x> -0.075 </x> <y> 0.0 </y> <z> 0.0 </z> </location>
        <orient unit="DEG"> <roll> 0 </roll> <pitch> 0 </pitch> <yaw> 0 </yaw> </orient>
      </thruster>
    </engine>
  </propulsion>

  <!-- Autopilot channels (heading, pitch, airspeed holds, yaw damper): Systems/ultrastick25e_autopilot.xml -->
  <system file="ultrastick25e_autopilot"/>

  <flight_control name="ultrastick25e_fcs">
    <!--
      Pilot/trim inputs (JSBSim's fcs/*-cmd-norm, written by the trim routine) plus the
      autopilot outputs (aapf/*-cmd-norm, zero while aapf/engage = 0). A normalised command of 1
      is 25 deg (0.4363 rad) on every surface (note 7): elevator trailing edge down (nose
      down), aileron right wing down, rudder trailing edge left (nose left).
    -->
    <channel name="pitch">
      <summer name="fcs/elevator-total-norm">
        <input> fcs/elevator-cmd-norm </input>
        <input> fcs/pitch-trim-cmd-norm </input>
        <input> aapf/elevator-cmd-norm </input>
        <clipto> <min> -1.0 </min> <max> 1.0 </max> </clipto>
      </summer>
      <pure_gain name="fcs/elevator-cmd-rad">
        <input> fcs/elevator-total-norm </input>
        <gain> 0.4363 </gain>
      </pure_gain>
      <!-- servo [1]: 8 Hz bandwidth (lag 50.27 rad/s), 150 deg/s, +-25 deg -->
      <actuator name="fcs/elevator-pos-rad">
        <input> fcs/elevator-cmd-rad </input>
        <lag> 50.27 </lag>
        <rate_limit> 2.61799 </rate_limit>
        <clipto> <min> -0.4363 </min> <max> 0.4363 </max> </clipto>
      </actuator>
    </channel>

    <channel name="roll">
      <summer name="fcs/aileron-total-norm">
        <input> fcs/aileron-cmd-norm </input>
        <input> aapf/aileron-cmd-norm </input>
        <clipto> <min> -1.0 </min> <max> 1.0 </max> </clipto>
      </summer>
      <pure_gain name="fcs/aileron-cmd-rad">
        <input> fcs/aileron-total-norm </input>
        <gain> 0.4363 </gain>
      </pure_gain>
      <!-- right wing down: left aileron trailing edge down, right aileron up (note 8) -->
      <actuator name="fcs/left-aileron-pos-rad">
        <input> fcs/aileron-cmd-rad </input>
        <lag> 50.27 </lag>
        <rate_limit> 2.61799 </rate_limit>
        <clipto> <min> -0.4363 </min> <max> 0.4363 </max> </clipto>
      </actuator>
      <actuator name="fcs/right-aileron-pos-rad">
        <input> -fcs/aileron-cmd-rad </input>
        <lag> 50.27 </lag>
        <rate_limit> 2.61799 </rate_limit>
        <clipto> <min> -0.4363 </min> <max> 0.4363 </max> </clipto>
      </actuator>
      <fcs_function name="fcs/effective-aileron-pos-rad">
        <function>
          <product> <value> 0.5 </value>
            <difference> <property> fcs/left-aileron-pos-rad </property>
                         <property> fcs/right-aileron-pos-rad </property> </difference>
          </product>
        </function>
      </fcs_function>
      <!-- the harness catalogue's elevon names, here the two aileron positions (note 9) -->
      <pure_gain name="fcs/elevon-left-pos-rad">
        <input> fcs/left-aileron-pos-rad </input>
        <gain> 1.0 </gain>
      </pure_gain>
      <pure_gain name="fcs/elevon-right-pos-rad">
        <input> fcs/right-aileron-pos-rad </input>
        <gain> 1.0 </gain>
      </pure_gain>
    </channel>

    <channel name="yaw">
      <summer name="fcs/rudder-total-norm">
        <input> fcs/rudder-cmd-norm </input>
        <input> aapf/rudder-cmd-norm </input>
        <clipto> <min> -1.0 </min> <max> 1.0 </max> </clipto>
      </summer>
      <pure_gain name="fcs/rudder-cmd-rad">
        <input> fcs/rudder-total-norm </input>
        <gain> 0.4363 </gain>
      </pure_gain>
      <actuator name="fcs/rudder-pos-rad">
        <input> fcs/rudder-cmd-rad </input>
        <lag> 50.27 </lag>
        <rate_limit> 2.61799 </rate_limit>
        <clipto> <min> -0.4363 </min> <max> 0.4363 </max> </clipto>
      </actuator>
    </channel>

    <channel name="throttle">
      <!-- Own property for the total, because JSBSim resets fcs/throttle-pos-norm to
           fcs/throttle-cmd-norm at the start of every FCS pass (the autopilot's
           anti-windup logic must see the previous frame's total). The throttle is the
           fraction of the motor's 240.2 W (Engines/ultrastick25e_motor.xml). -->
      <summer name="fcs/throttle-total-norm">
        <input> fcs/throttle-cmd-norm </input>
        <input> aapf/throttle-cmd-norm </input>
        <clipto> <min> 0.0 </min> <max> 1.0 </max> </clipto>
        <output> fcs/throttle-pos-norm </output>
      </summer>
    </channel>
  </flight_control>

  <aerodynamics>
    <!-- BEGIN GENERATED by tools/make_aero.py (source numbers: tools/source_data.py) -->
    <function name="aero/ultrastick/vt-mps">
      <description> true airspeed, m/s: the source's table row variable </description>
      <product> <property> velocities/vt-fps </property> <value> 0.3048 </value> </product>
    </function>
    <!-- ==================== CL ==================== -->
    <function name="aero/ultrastick/CL-zero">
      <description> CL_zero = CL_tot - CL_alpha alpha_trim - CL_de de_trim </description>
      <table>
        <independentVar lookup="row">aero/ultrastick/vt-mps</independentVar>
        <tableData>
            10  0.058258
            12  0.0189042
            14  0.00737967
            16  0.00326409
            18  0.00159628
            20  0.000845557
            25  0.000212917
            30  6.93184e-05
            40  1.58673e-05
        </tableData>
      </table>
    </function>
    <function name="aero/ultrastick/CL-alpha">
      <description> CL_alpha alpha </description>
      <product>
        <property> aero/alpha-rad </property>
        <table>
          <independentVar lookup="row">aero/ultrastick/vt-mps</independentVar>
          <tableData>
              10  3.60132
              12  3.79779
              14  3.87973
              16  3.91898
              18  3.93971
              20  3.9515
              25  3.96469
              30  3.96939
              40  3.97235
          </tableData>
        </table>
      </product>
    </function>
    <function name="aero/ultrastick/CL-beta">
      <description> int CL_beta dbeta (even in beta) </description>
      <table>
        <independentVar lookup="row">aero/ultrastick/vt-mps</independentVar>
        <independentVar lookup="column">aero/beta-rad</independentVar>
        <tableData>
                  -0.34907   -0.17453   -0.08727    0.00000    0.08727    0.17453    0.34907
            10   -0.086364  -0.028731  -0.007161   0.000000  -0.007162  -0.028732  -0.086367
            12   -0.061897  -0.020588  -0.005130   0.000000  -0.005131  -0.020589  -0.061899
            14   -0.046910  -0.015602  -0.003887   0.000000  -0.003887  -0.015602  -0.046911
            16   -0.037098  -0.012338  -0.003074   0.000000  -0.003074  -0.012338  -0.037099
            18   -0.030335  -0.010088  -0.002513   0.000000  -0.002513  -0.010088  -0.030335
            20   -0.025478  -0.008473  -0.002111   0.000000  -0.002111  -0.008473  -0.025479
            25   -0.017996  -0.005984  -0.001491   0.000000  -0.001491  -0.005984  -0.017996
            30   -0.013916  -0.004627  -0.001153   0.000000  -0.001153  -0.004627  -0.013916
            40   -0.009849  -0.003275  -0.000816   0.000000  -0.000816  -0.003275  -0.009849
        </tableData>
      </table>
    </function>
    <function name="aero/ultrastick/CL-q">
      <description> CL_q q c/(2V) </description>
      <product>
        <property> aero/ci2vel </property>
        <property> velocities/q-aero-rad_sec </property>
        <table>
          <independentVar lookup="row">aero/ultrastick/vt-mps</independentVar>
          <tableData>
              10  7.4999
              12  7.77389
              14  7.90749
              16  7.98294
              18  8.02982
              20  8.06101
              25  8.10516
              30  8.12728
              40  8.148
          </tableData>
        </table>
      </product>
    </function>
    <function name="aero/ultrastick/CL-de">
      <description> CL_de de </description>
      <product>
        <property> fcs/elevator-pos-rad </property>
        <table>
          <independentVar lookup="row">aero/ultrastick/vt-mps</independentVar>
          <tableData>
              10  0.488045
              12  0.51211
              14  0.522022
              16  0.52672
              18  0.529241
              20  0.530674
              25  0.532278
              30  0.532851
              40  0.533252
          </tableData>
        </table>
      </product>
    </function>
    <function name="aero/ultrastick/CL-daL">
      <description> CL_daL daL </description>
      <product>
        <property> fcs/left-aileron-pos-rad </property>
        <table>
          <independentVar lookup="row">aero/ultrastick/vt-mps</independentVar>
          <tableData>
              10  0.367782
              12  0.3907
              14  0.400096
              16  0.404565
              18  0.406915
              20  0.40829
              25  0.409779
              30  0.410295
              40  0.410639
          </tableData>
        </table>
      </product>
    </function>
    <function name="aero/ultrastick/CL-daR">
      <description> CL_daR daR </description>
      <product>
        <property> fcs/right-aileron-pos-rad </property>
        <table>
          <independentVar lookup="row">aero/ultrastick/vt-mps</independentVar>
          <tableData>
              10  0.367782
              12  0.3907
              14  0.400096
              16  0.404565
              18  0.406915
              20  0.40829
              25  0.409779
              30  0.410295
              40  0.410639
          </tableData>
        </table>
      </product>
    </function>
    <function name="aero/ultrastick/CL">
      <description> total CL </description>
      <sum>
        <property> aero/ultrastick/CL-zero </property>
        <property> aero/ultrastick/CL-alpha </property>
        <property> aero/ultrastick/CL-beta </property>
        <property> aero/ultrastick/CL-q </property>
        <property> aero/ultrastick/CL-de </property>
        <property> aero/ultrastick/CL-daL </property>
        <property> aero/ultrastick/CL-daR </property>
      </sum>
    </function>
    <!-- ==================== CY ==================== -->
    <function name="aero/ultrastick/CY-beta">
      <description> int CY_beta dbeta </description>
      <table>
        <independentVar lookup="row">aero/ultrastick/vt-mps</independentVar>
        <independentVar lookup="column">aero/beta-rad</independentVar>
        <tableData>
                  -0.34907   -0.17453   -0.08727    0.00000    0.08727    0.17453    0.34907
            10    0.043128   0.021293   0.010539   0.000000  -0.010539  -0.021293  -0.043127
            12    0.041634   0.020708   0.010311   0.000000  -0.010311  -0.020708  -0.041633
            14    0.040712   0.020312   0.010139   0.000000  -0.010139  -0.020312  -0.040712
            16    0.040102   0.020039   0.010015   0.000000  -0.010015  -0.020039  -0.040102
            18    0.039677   0.019843   0.009924   0.000000  -0.009924  -0.019843  -0.039677
            20    0.039370   0.019700   0.009856   0.000000  -0.009856  -0.019700  -0.039370
            25    0.038894   0.019473   0.009747   0.000000  -0.009747  -0.019473  -0.038894
            30    0.038632   0.019347   0.009686   0.000000  -0.009686  -0.019347  -0.038632
            40    0.038369   0.019219   0.009623   0.000000  -0.009623  -0.019219  -0.038369
        </tableData>
      </table>
    </function>
    <function name="aero/ultrastick/CY-p">
      <description> CY_p p b/(2V) </description>
      <product>
        <property> aero/bi2vel </property>
        <property> velocities/p-aero-rad_sec </property>
        <table>
          <independentVar lookup="row">aero/ultrastick/vt-mps</independentVar>
          <tableData>
              10  0.392204
              12  0.270048
              14  0.196059
              16  0.148078
              18  0.115242
              20  0.091796
              25  0.055897
              30  0.036446
              40  0.017146
          </tableData>
        </table>
      </product>
    </function>
    <function name="aero/ultrastick/CY-r">
      <description> CY_r r b/(2V) </description>
      <product>
        <property> aero/bi2vel </property>
        <property> velocities/r-aero-rad_sec </property>
        <table>
          <independentVar lookup="row">aero/ultrastick/vt-mps</independentVar>
          <tableData>
              10  0.024595
              12  0.082979
              14  0.105366
              16  0.115283
              18  0.120091
              20  0.122563
              25  0.124819
              30  0.125276
              40  0.125198
          </tableData>
        </table>
      </product>
    </function>
    <function name="aero/ultrastick/CY-daL">
      <description> CY_daL daL </description>
      <product>
        <property> fcs/left-aileron-pos-rad </property>
        <table>
          <independentVar lookup="row">aero/ultrastick/vt-mps</independentVar>
          <tableData>
              10  0
              12  0.000171887
              14  0.000229183
              16  0.000286479
              18  0.000343775
              20  0.000343775
              25  0.00040107
              30  0.00040107
              40  0.000458366
          </tableData>
        </table>
      </product>
    </function>
    <function name="aero/ultrastick/CY-daR">
      <description> CY_daR daR </description>
      <product>
        <property> fcs/right-aileron-pos-rad </property>
        <table>
          <independentVar lookup="row">aero/ultrastick/vt-mps</independentVar>
          <tableData>
              10  0
              12  -0.000171887
              14  -0.000229183
              16  -0.000286479
              18  -0.000343775
              20  -0.000343775
              25  -0.00040107
              30  -0.00040107
              40  -0.000458366
          </tableData>
        </table>
      </product>
    </function>
    <function name="aero/ultrastick/CY-dr">
      <description> CY_dr dr </description>
      <product>
        <property> fcs/rudder-pos-rad </property>
        <table>
          <independentVar lookup="row">aero/ultrastick/vt-mps</independentVar>
          <tableData>
              10  0.100038
              12  0.100898
              14  0.100497
              16  0.0998665
              18  0.0992936
              20  0.0988352
              25  0.0979758
              30  0.0974601
              40  0.0968872
          </tableData>
        </table>
      </product>
    </function>
    <function name="aero/ultrastick/CY">
      <description> total CY </description>
      <sum>
        <property> aero/ultrastick/CY-beta </property>
        <property> aero/ultrastick/CY-p </property>
        <property> aero/ultrastick/CY-r </property>
        <property> aero/ultrastick/CY-daL </property>
        <property> aero/ultrastick/CY-daR </property>
        <property> aero/ultrastick/CY-dr </property>
      </sum>
    </function>
    <!-- ==================== Cl ==================== -->
    <function name="aero/ultrastick/Cl-beta">
      <description> int Cl_beta dbeta </description>
      <table>
        <independentVar lookup="row">aero/ultrastick/vt-mps</independentVar>
        <independentVar lookup="column">aero/beta-rad</independentVar>
        <tableData>
                  -0.34907   -0.17453   -0.08727    0.00000    0.08727    0.17453    0.34907
            10    0.041078   0.020865   0.010563   0.000000  -0.010563  -0.020865  -0.041078
            12    0.029190   0.014798   0.007480   0.000000  -0.007480  -0.014798  -0.029190
            14    0.021731   0.011007   0.005560   0.000000  -0.005560  -0.011007  -0.021731
            16    0.016807   0.008509   0.004296   0.000000  -0.004296  -0.008509  -0.016807
            18    0.013402   0.006782   0.003424   0.000000  -0.003424  -0.006782  -0.013402
            20    0.010954   0.005542   0.002797   0.000000  -0.002797  -0.005542  -0.010954
            25    0.007179   0.003629   0.001830   0.000000  -0.001830  -0.003629  -0.007179
            30    0.005120   0.002587   0.001304   0.000000  -0.001304  -0.002587  -0.005120
            40    0.003069   0.001548   0.000779   0.000000  -0.000779  -0.001548  -0.003069
        </tableData>
      </table>
    </function>
    <function name="aero/ultrastick/Cl-p">
      <description> Cl_p p b/(2V) </description>
      <product>
        <property> aero/bi2vel </property>
        <property> velocities/p-aero-rad_sec </property>
        <table>
          <independentVar lookup="row">aero/ultrastick/vt-mps</independentVar>
          <tableData>
              10  -0.36093
              12  -0.38006
              14  -0.388288
              16  -0.392379
              18  -0.394629
              20  -0.395966
              25  -0.397578
              30  -0.398231
              40  -0.398726
          </tableData>
        </table>
      </product>
    </function>
    <function name="aero/ultrastick/Cl-r">
      <description> Cl_r r b/(2V) </description>
      <product>
        <property> aero/bi2vel </property>
        <property> velocities/r-aero-rad_sec </property>
        <table>
          <independentVar lookup="row">aero/ultrastick/vt-mps</independentVar>
          <tableData>
              10  0.250267
              12  0.174118
              14  0.128344
              16  0.098639
              18  0.078263
              20  0.06368
              25  0.041279
              30  0.0291
              40  0.016981
          </tableData>
        </table>
      </product>
    </function>
    <function name="aero/ultrastick/Cl-daL">
      <description> Cl_daL daL </description>
      <product>
        <property> fcs/left-aileron-pos-rad </property>
        <table>
          <independentVar lookup="row">aero/ultrastick/vt-mps</independentVar>
          <tableData>
              10  0.101471
              12  0.10657
              14  0.10869
              16  0.109664
              18  0.11018
              20  0.110466
              25  0.11081
              30  0.110925
              40  0.110982
          </tableData>
        </table>
      </product>
    </function>
    <function name="aero/ultrastick/Cl-daR">
      <description> Cl_daR daR </description>
      <product>
        <property> fcs/right-aileron-pos-rad </property>
        <table>
          <independentVar lookup="row">aero/ultrastick/vt-mps</independentVar>
          <tableData>
              10  -0.101471
              12  -0.10657
              14  -0.10869
              16  -0.109664
              18  -0.11018
              20  -0.110466
              25  -0.11081
              30  -0.110925
              40  -0.110982
          </tableData>
        </table>
      </product>
    </function>
    <function name="aero/ultrastick/Cl-dr">
      <description> Cl_dr dr </description>
      <product>
        <property> fcs/rudder-pos-rad </property>
        <table>
          <independentVar lookup="row">aero/ultrastick/vt-mps</independentVar>
          <tableData>
              10  -0.000171887
              12  0.000343775
              14  0.000630254
              16  0.000859437
              18  0.000974028
              20  0.00103132
              25  0.00120321
              30  0.00126051
              40  0.0013178
          </tableData>
        </table>
      </product>
    </function>
    <function name="aero/ultrastick/Cl">
      <description> total Cl </description>
      <sum>
        <property> aero/ultrastick/Cl-beta </property>
        <property> aero/ultrastick/Cl-p </property>
        <property> aero/ultrastick/Cl-r </property>
        <property> aero/ultrastick/Cl-daL </property>
        <property> aero/ultrastick/Cl-daR </property>
        <property> aero/ultrastick/Cl-dr </property>
      </sum>
    </function>
    <!-- ==================== Cm ==================== -->
    <function name="aero/ultrastick/Cm-zero">
      <description> Cm_zero = -Cm_alpha alpha_trim - Cm_de de_trim (Cm_tot = 0 at the source's trim) </description>
      <table>
        <independentVar lookup="row">aero/ultrastick/vt-mps</independentVar>
        <tableData>
            10  0.0665829
            12  0.0255697
            14  0.0120975
            16  0.00650991
            18  0.00383492
            20  0.00241082
            25  0.000925749
            30  0.000431201
            40  0.000130898
        </tableData>
      </table>
    </function>
    <function name="aero/ultrastick/Cm-alpha">
      <description> Cm_alpha alpha </description>
      <product>
        <property> aero/alpha-rad </property>
        <table>
          <independentVar lookup="row">aero/ultrastick/vt-mps</independentVar>
          <tableData>
              10  -1.82652
              12  -1.74301
              14  -1.69707
              16  -1.66841
              18  -1.64915
              20  -1.63553
              25  -1.61482
              30  -1.60365
              40  -1.59258
          </tableData>
        </table>
      </product>
    </function>
    <function name="aero/ultrastick/Cm-beta">
      <description> int Cm_beta dbeta (even in beta) </description>
      <table>
        <independentVar lookup="row">aero/ultrastick/vt-mps</independentVar>
        <independentVar lookup="column">aero/beta-rad</independentVar>
        <tableData>
                  -0.34907   -0.17453   -0.08727    0.00000    0.08727    0.17453    0.34907
            10    0.004755   0.001617   0.000416   0.000000   0.000418   0.001621   0.004764
            12    0.008197   0.002740   0.000688   0.000000   0.000689   0.002743   0.008202
            14    0.009572   0.003190   0.000797   0.000000   0.000798   0.003191   0.009574
            16    0.010231   0.003406   0.000850   0.000000   0.000850   0.003407   0.010232
            18    0.010584   0.003522   0.000878   0.000000   0.000878   0.003522   0.010584
            20    0.010788   0.003589   0.000894   0.000000   0.000895   0.003589   0.010788
            25    0.011024   0.003666   0.000913   0.000000   0.000913   0.003666   0.011024
            30    0.011113   0.003695   0.000920   0.000000   0.000920   0.003695   0.011113
            40    0.011173   0.003715   0.000925   0.000000   0.000925   0.003715   0.011173
        </tableData>
      </table>
    </function>
    <function name="aero/ultrastick/Cm-q">
      <description> Cm_q q c/(2V) </description>
      <product>
        <property> aero/ci2vel </property>
        <property> velocities/q-aero-rad_sec </property>
        <table>
          <independentVar lookup="row">aero/ultrastick/vt-mps</independentVar>
          <tableData>
              10  -10.3712
              12  -10.6766
              14  -10.8046
              16  -10.8684
              18  -10.9038
              20  -10.9252
              25  -10.9518
              30  -10.9632
              40  -10.9723
          </tableData>
        </table>
      </product>
    </function>
    <function name="aero/ultrastick/Cm-de">
      <description> Cm_de de </description>
      <product>
        <property> fcs/elevator-pos-rad </property>
        <table>
          <independentVar lookup="row">aero/ultrastick/vt-mps</independentVar>
          <tableData>
              10  -1.16328
              12  -1.22441
              14  -1.24956
              16  -1.26171
              18  -1.26818
              20  -1.27197
              25  -1.27632
              30  -1.27798
              40  -1.27919
          </tableData>
        </table>
      </product>
    </function>
    <function name="aero/ultrastick/Cm-daL">
      <description> Cm_daL daL </description>
      <product>
        <property> fcs/left-aileron-pos-rad </property>
        <table>
          <independentVar lookup="row">aero/ultrastick/vt-mps</independentVar>
          <tableData>
              10  -0.159741
              12  -0.166043
              14  -0.168278
              16  -0.169194
              18  -0.169596
              20  -0.16971
              25  -0.169767
              30  -0.16971
              40  -0.169596
          </tableData>
        </table>
      </product>
    </function>
    <function name="aero/ultrastick/Cm-daR">
      <description> Cm_daR daR </description>
      <product>
        <property> fcs/right-aileron-pos-rad </property>
        <table>
          <independentVar lookup="row">aero/ultrastick/vt-mps</independentVar>
          <tableData>
              10  -0.159741
              12  -0.166043
              14  -0.168278
              16  -0.169194
              18  -0.169596
              20  -0.16971
              25  -0.169767
              30  -0.16971
              40  -0.169596
          </tableData>
        </table>
      </product>
    </function>
    <function name="aero/ultrastick/Cm">
      <description> total Cm </description>
      <sum>
        <property> aero/ultrastick/Cm-zero </property>
        <property> aero/ultrastick/Cm-alpha </property>
        <property> aero/ultrastick/Cm-beta </property>
        <property> aero/ultrastick/Cm-q </property>
        <property> aero/ultrastick/Cm-de </property>
        <property> aero/ultrastick/Cm-daL </property>
        <property> aero/ultrastick/Cm-daR </property>
      </sum>
    </function>
    <!-- ==================== Cn ==================== -->
    <function name="aero/ultrastick/Cn-beta">
      <description> int Cn_beta dbeta </description>
      <table>
        <independentVar lookup="row">aero/ultrastick/vt-mps</independentVar>
        <independentVar lookup="column">aero/beta-rad</independentVar>
        <tableData>
                  -0.34907   -0.17453   -0.08727    0.00000    0.08727    0.17453    0.34907
            10   -0.035077  -0.017377  -0.008625   0.000000   0.008625   0.017377   0.035077
            12   -0.026642  -0.013246  -0.006593   0.000000   0.006593   0.013246   0.026642
            14   -0.023014  -0.011465  -0.005716   0.000000   0.005716   0.011465   0.023014
            16   -0.021182  -0.010565  -0.005272   0.000000   0.005272   0.010565   0.021182
            18   -0.020153  -0.010059  -0.005022   0.000000   0.005022   0.010059   0.020153
            20   -0.019526  -0.009751  -0.004870   0.000000   0.004870   0.009751   0.019526
            25   -0.018740  -0.009364  -0.004679   0.000000   0.004679   0.009364   0.018740
            30   -0.018400  -0.009196  -0.004597   0.000000   0.004597   0.009196   0.018400
            40   -0.018124  -0.009060  -0.004529   0.000000   0.004529   0.009060   0.018124
        </tableData>
      </table>
    </function>
    <function name="aero/ultrastick/Cn-p">
      <description> Cn_p p b/(2V) </description>
      <product>
        <property> aero/bi2vel </property>
        <property> velocities/p-aero-rad_sec </property>
        <table>
          <independentVar lookup="row">aero/ultrastick/vt-mps</independentVar>
          <tableData>
              10  -0.104429
              12  -0.067147
              14  -0.047023
              16  -0.034644
              18  -0.026404
              20  -0.020614
              25  -0.011871
              30  -0.007184
              40  -0.00256
          </tableData>
        </table>
      </product>
    </function>
    <function name="aero/ultrastick/Cn-r">
      <description> Cn_r r b/(2V) </description>
      <product>
        <property> aero/bi2vel </property>
        <property> velocities/r-aero-rad_sec </property>
        <table>
          <independentVar lookup="row">aero/ultrastick/vt-mps</independentVar>
          <tableData>
              10  -0.086821
              12  -0.07535
              14  -0.069698
              16  -0.066558
              18  -0.06465
              20  -0.063409
              25  -0.061706
              30  -0.060883
              40  -0.060138
          </tableData>
        </table>
      </product>
    </function>
    <function name="aero/ultrastick/Cn-daL">
      <description> Cn_daL daL </description>
      <product>
        <property> fcs/left-aileron-pos-rad </property>
        <table>
          <independentVar lookup="row">aero/ultrastick/vt-mps</independentVar>
          <tableData>
              10  0.00578687
              12  0.00395341
              14  0.00286479
              16  0.00217724
              18  0.00166158
              20  0.0013178
              25  0.000802141
              30  0.000458366
              40  0.000171887
          </tableData>
        </table>
      </product>
    </function>
    <function name="aero/ultrastick/Cn-daR">
      <description> Cn_daR daR </description>
      <product>
        <property> fcs/right-aileron-pos-rad </property>
        <table>
          <independentVar lookup="row">aero/ultrastick/vt-mps</independentVar>
          <tableData>
              10  -0.00578687
              12  -0.00395341
              14  -0.00286479
              16  -0.00217724
              18  -0.00166158
              20  -0.0013178
              25  -0.000802141
              30  -0.000458366
              40  -0.000171887
          </tableData>
        </table>
      </product>
    </function>
    <function name="aero/ultrastick/Cn-dr">
      <description> Cn_dr dr </description>
      <product>
        <property> fcs/rudder-pos-rad </property>
        <table>
          <independentVar lookup="row">aero/ultrastick/vt-mps</independentVar>
          <tableData>
              10  -0.0533997
              12  -0.0535143
              14  -0.0530559
              16  -0.0525975
              18  -0.0522538
              20  -0.05191
              25  -0.0513943
              30  -0.0510505
              40  -0.0507068
          </tableData>
        </table>
      </product>
    </function>
    <function name="aero/ultrastick/Cn">
      <description> total Cn </description>
      <sum>
        <property> aero/ultrastick/Cn-beta </property>
        <property> aero/ultrastick/Cn-p </property>
        <property> aero/ultrastick/Cn-r </property>
        <property> aero/ultrastick/Cn-daL </property>
        <property> aero/ultrastick/Cn-daR </property>
        <property> aero/ultrastick/Cn-dr </property>
      </sum>
    </function>
    <!-- ==================== CD ==================== -->
    <function name="aero/ultrastick/CL-minD">
      <description> CL at minimum drag, CL_tot - sqrt(CD_ind pi AR osw) </description>
      <table>
        <independentVar lookup="row">aero/ultrastick/vt-mps</independentVar>
        <tableData>
            10  -0.11367
            12  -0.076798
            14  -0.0557278
            16  -0.0424584
            18  -0.033425
            20  -0.0270812
            25  -0.0171926
            30  -0.0121338
            40  -0.0065824
        </tableData>
      </table>
    </function>
    <function name="aero/ultrastick/pi-AR-osw">
      <description> pi AR osw, AR = b^2/S = 5.1615 </description>
      <table>
        <independentVar lookup="row">aero/ultrastick/vt-mps</independentVar>
        <tableData>
            10  12.7437
            12  12.854
            14  12.9124
            16  12.9497
            18  12.9724
            20  12.9902
            25  13.0145
            30  13.0275
            40  13.0421
        </tableData>
      </table>
    </function>
    <function name="aero/ultrastick/CD-induced">
      <description> (CL - CL_minD)^2 / (pi AR osw) </description>
      <quotient>
        <pow> <difference> <property> aero/ultrastick/CL </property> <property> aero/ultrastick/CL-minD </property> </difference> <value> 2.0 </value> </pow>
        <property> aero/ultrastick/pi-AR-osw </property>
      </quotient>
    </function>
    <function name="aero/ultrastick/CD-de">
      <description> CD_de de </description>
      <product>
        <property> fcs/elevator-pos-rad </property>
        <table>
          <independentVar lookup="row">aero/ultrastick/vt-mps</independentVar>
          <tableData>
              10  0.0173033
              12  0.0136937
              14  0.0107143
              16  0.00847978
              18  0.00687549
              20  0.00567228
              25  0.00372423
              30  0.00263561
              40  0.00148969
          </tableData>
        </table>
      </product>
    </function>
    <function name="aero/ultrastick/CD-daL">
      <description> CD_daL daL </description>
      <product>
        <property> fcs/left-aileron-pos-rad </property>
        <table>
          <independentVar lookup="row">aero/ultrastick/vt-mps</independentVar>
          <tableData>
              10  0.0644005
              12  0.0448626
              14  0.0329451
              16  0.0252101
              18  0.0198816
              20  0.0161001
              25  0.0103132
              30  0.00716197
              40  0.0040107
          </tableData>
        </table>
      </product>
    </function>
    <function name="aero/ultrastick/CD-daR">
      <description> CD_daR daR </description>
      <product>
        <property> fcs/right-aileron-pos-rad </property>
        <table>
          <independentVar lookup="row">aero/ultrastick/vt-mps</independentVar>
          <tableData>
              10  0.0644005
              12  0.0448626
              14  0.0329451
              16  0.0252101
              18  0.0198816
              20  0.0161001
              25  0.0103132
              30  0.00716197
              40  0.0040107
          </tableData>
        </table>
      </product>
    </function>
    <function name="aero/ultrastick/CD">
      <description> total CD </description>
      <sum>
        <value> 0.0434 </value>
        <property> aero/ultrastick/CD-induced </property>
        <property> aero/ultrastick/CD-de </property>
        <property> aero/ultrastick/CD-daL </property>
        <property> aero/ultrastick/CD-daR </property>
      </sum>
    </function>
    <axis name="DRAG">
      <function name="aero/force/ultrastick-CD">
        <description> qbar S CD </description>
        <product> <property> aero/qbar-psf </property> <property> metrics/Sw-sqft </property> <property> aero/ultrastick/CD </property> </product>
      </function>
    </axis>
    <axis name="SIDE">
      <function name="aero/force/ultrastick-CY">
        <description> qbar S CY </description>
        <product> <property> aero/qbar-psf </property> <property> metrics/Sw-sqft </property> <property> aero/ultrastick/CY </property> </product>
      </function>
    </axis>
    <axis name="LIFT">
      <function name="aero/force/ultrastick-CL">
        <description> qbar S CL </description>
        <product> <property> aero/qbar-psf </property> <property> metrics/Sw-sqft </property> <property> aero/ultrastick/CL </property> </product>
      </function>
    </axis>
    <axis name="ROLL">
      <function name="aero/moment/ultrastick-Cl">
        <description> qbar S b Cl </description>
        <product> <property> aero/qbar-psf </property> <property> metrics/Sw-sqft </property> <property> metrics/bw-ft </property> <property> aero/ultrastick/Cl </property> </product>
      </function>
    </axis>
    <axis name="PITCH">
      <function name="aero/moment/ultrastick-Cm">
        <description> qbar S c Cm </description>
        <product> <property> aero/qbar-psf </property> <property> metrics/Sw-sqft </property> <property> metrics/cbarw-ft </property> <property> aero/ultrastick/Cm </property> </product>
      </function>
      <function name="aero/moment/ultrastick-pitch-gyro-correction">
        <description> cancels the excess propeller inertia's gyroscopic moment (header note 11) </description>
        <product> <value> -1.3137e-05 </value> <property> propulsion/engine/propeller-rpm </property> <property> velocities/r-rad_sec </property> </product>
      </function>
    </axis>
    <axis name="YAW">
      <function name="aero/moment/ultrastick-Cn">
        <description> qbar S b Cn </description>
        <product> <property> aero/qbar-psf </property> <property> metrics/Sw-sqft </property> <property> metrics/bw-ft </property> <property> aero/ultrastick/Cn </property> </product>
      </function>
      <function name="aero/moment/ultrastick-yaw-gyro-correction">
        <description> cancels the excess propeller inertia's gyroscopic moment (header note 11) </description>
        <product> <value> 1.3137e-05 </value> <property> propulsion/engine/propeller-rpm </property> <property> velocities/q-rad_sec </property> </product>
      </function>
    </axis>
    <!-- END GENERATED -->
  </aerodynamics>

</fdm_config>
