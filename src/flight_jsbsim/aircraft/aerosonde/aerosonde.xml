<?xml version="1.0"?>
<!--
  The Aerosonde, a small fixed-wing UAV (13.5 kg, 2.9 m span, piston engine and propeller), for
  JSBSim: csc3d's six-degree-of-freedom aircraft (docs/fly6dof.md).

  Source of every number: R. W. Beard and T. W. McLain, "Small Unmanned Aircraft: Theory and
  Practice", Princeton University Press, 2012, appendix E (the Aerosonde's physical parameters
  and aerodynamic coefficients), with the book's model of chapter 4:
  - lift   C_L = (1 - sigma(alpha)) (C_L0 + C_La alpha) + sigma(alpha) 2 sign(alpha) sin^2(alpha) cos(alpha)
           + C_Lq c q / (2 Va) + C_Lde de,
    sigma(alpha) = (1 + e^(-M (alpha - a0)) + e^(M (alpha + a0))) / ((1 + e^(-M (alpha - a0))) (1 + e^(M (alpha + a0))))
    (eq. 4.9 and 4.10: the linear lift blended into a flat plate's past the stall at a0);
  - drag   C_D = C_Dp + (C_L0 + C_La alpha)^2 / (pi e AR) (eq. 4.11);
  - side force, rolling, pitching and yawing moments linear in beta, p, q, r and the surfaces
    (eq. 4.14 to 4.16);
  - thrust T = 1/2 rho S_prop C_prop ((k_motor dt)^2 - Va^2) along the body x axis (eq. 4.18),
    dt the throttle in [0, 1].
  The actuators are csc3d's: surfaces within +-30 degrees, a first-order lag of 0.05 s and a
  rate limit of 300 degrees a second; the throttle within [0, 1]. All forces and moments act at
  the centre of gravity (the coefficients are about it).
-->
<fdm_config name="aerosonde" version="2.0" release="ALPHA">
  <fileheader>
    <author>csc3d</author>
    <description>Aerosonde UAV (Beard and McLain 2012, appendix E)</description>
    <reference refID="BM2012" author="R. W. Beard and T. W. McLain"
               title="Small Unmanned Aircraft: Theory and Practice, appendix E" date="2012"/>
  </fileheader>

  <metrics>
    <wingarea unit="M2"> 0.55 </wingarea>
    <wingspan unit="M"> 2.8956 </wingspan>
    <chord unit="M"> 0.18994 </chord>
    <htailarea unit="M2"> 0 </htailarea>
    <htailarm unit="M"> 0 </htailarm>
    <vtailarea unit="M2"> 0 </vtailarea>
    <vtailarm unit="M"> 0 </vtailarm>
    <location name="AERORP" unit="M"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location>
    <location name="EYEPOINT" unit="M"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location>
    <location name="VRP" unit="M"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location>
  </metrics>

  <mass_balance>
    <ixx unit="KG*M2"> 0.8244 </ixx>
    <iyy unit="KG*M2"> 1.135 </iyy>
    <izz unit="KG*M2"> 1.759 </izz>
    <!-- JSBSim's element holds minus the product of inertia (its default convention): J_xz = 0.1204 -->
    <ixz unit="KG*M2"> -0.1204 </ixz>
    <emptywt unit="KG"> 13.5 </emptywt>
    <location name="CG" unit="M"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location>
  </mass_balance>

  <ground_reactions>
    <!-- touch points only: the flights are airborne -->
    <contact type="STRUCTURE" name="NOSE">
      <location unit="M"> <x> -0.8 </x> <y> 0 </y> <z> -0.15 </z> </location>
      <static_friction> 0.8 </static_friction> <dynamic_friction> 0.5 </dynamic_friction>
      <spring_coeff unit="N/M"> 5000 </spring_coeff> <damping_coeff unit="N/M/SEC"> 500 </damping_coeff>
    </contact>
    <contact type="STRUCTURE" name="LEFT_TIP">
      <location unit="M"> <x> 0.2 </x> <y> -1.45 </y> <z> -0.15 </z> </location>
      <static_friction> 0.8 </static_friction> <dynamic_friction> 0.5 </dynamic_friction>
      <spring_coeff unit="N/M"> 5000 </spring_coeff> <damping_coeff unit="N/M/SEC"> 500 </damping_coeff>
    </contact>
    <contact type="STRUCTURE" name="RIGHT_TIP">
      <location unit="M"> <x> 0.2 </x> <y> 1.45 </y> <z> -0.15 </z> </location>
      <static_friction> 0.8 </static_friction> <dynamic_friction> 0.5 </dynamic_friction>
      <spring_coeff unit="N/M"> 5000 </spring_coeff> <damping_coeff unit="N/M/SEC"> 500 </damping_coeff>
    </contact>
  </ground_reactions>

  <flight_control name="aerosonde">
    <property value="0"> fcs/aerosonde/elevator-cmd-rad </property>
    <property value="0"> fcs/aerosonde/aileron-cmd-rad </property>
    <property value="0"> fcs/aerosonde/rudder-cmd-rad </property>
    <property value="0"> fcs/aerosonde/throttle-cmd </property>
    <channel name="surfaces">
      <actuator name="fcs/aerosonde/elevator">
        <input> fcs/aerosonde/elevator-cmd-rad </input>
        <lag> 20 </lag>
        <rate_limit> 5.236 </rate_limit>
        <clipto> <min> -0.5236 </min> <max> 0.5236 </max> </clipto>
        <output> fcs/aerosonde/elevator-pos-rad </output>
      </actuator>
      <actuator name="fcs/aerosonde/aileron">
        <input> fcs/aerosonde/aileron-cmd-rad </input>
        <lag> 20 </lag>
        <rate_limit> 5.236 </rate_limit>
        <clipto> <min> -0.5236 </min> <max> 0.5236 </max> </clipto>
        <output> fcs/aerosonde/aileron-pos-rad </output>
      </actuator>
      <actuator name="fcs/aerosonde/rudder">
        <input> fcs/aerosonde/rudder-cmd-rad </input>
        <lag> 20 </lag>
        <rate_limit> 5.236 </rate_limit>
        <clipto> <min> -0.5236 </min> <max> 0.5236 </max> </clipto>
        <output> fcs/aerosonde/rudder-pos-rad </output>
      </actuator>
    </channel>
    <channel name="engine">
      <pure_gain name="fcs/aerosonde/throttle">
        <input> fcs/aerosonde/throttle-cmd </input>
        <gain> 1 </gain>
        <clipto> <min> 0 </min> <max> 1 </max> </clipto>
        <output> fcs/aerosonde/throttle-pos </output>
      </pure_gain>
    </channel>
  </flight_control>

  <external_reactions>
    <!-- T = 1/2 rho S_prop C_prop ((k_motor dt)^2 - Va^2), S_prop 0.2027 m^2, C_prop 1,
         k_motor 80 m/s; in lbf from rho in slug/ft^3 and Va in ft/s:
         1/2 S_prop C_prop = 0.10135 m^2 = 1.090924 ft^2, k_motor = 262.4672 ft/s -->
    <force name="thrust" frame="BODY">
      <function>
        <product>
          <value> 1.090924 </value>
          <property> atmosphere/rho-slugs_ft3 </property>
          <difference>
            <pow> <product> <value> 262.4672 </value> <property> fcs/aerosonde/throttle-pos </property> </product> <value> 2 </value> </pow>
            <pow> <property> velocities/vt-fps </property> <value> 2 </value> </pow>
          </difference>
        </product>
      </function>
      <location unit="M"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location>
      <direction> <x> 1 </x> <y> 0 </y> <z> 0 </z> </direction>
    </force>
  </external_reactions>

  <aerodynamics>
    <!-- sigma(alpha), M = 50, alpha0 = 0.4712 rad (eq. 4.10) -->
    <function name="aero/aerosonde/sigma">
      <quotient>
        <sum>
          <value> 1 </value>
          <exp> <product> <value> -50 </value> <difference> <property> aero/alpha-rad </property> <value> 0.4712 </value> </difference> </product> </exp>
          <exp> <product> <value> 50 </value> <sum> <property> aero/alpha-rad </property> <value> 0.4712 </value> </sum> </product> </exp>
        </sum>
        <product>
          <sum> <value> 1 </value> <exp> <product> <value> -50 </value> <difference> <property> aero/alpha-rad </property> <value> 0.4712 </value> </difference> </product> </exp> </sum>
          <sum> <value> 1 </value> <exp> <product> <value> 50 </value> <sum> <property> aero/alpha-rad </property> <value> 0.4712 </value> </sum> </product> </exp> </sum>
        </product>
      </quotient>
    </function>
    <!-- the linear lift C_L0 + C_La alpha: C_L0 = 0.28, C_La = 3.45 -->
    <function name="aero/aerosonde/CL-linear">
      <sum> <value> 0.28 </value> <product> <value> 3.45 </value> <property> aero/alpha-rad </property> </product> </sum>
    </function>

    <axis name="LIFT">
      <function name="aero/force/lift">
        <description>Lift: the blended C_L(alpha), C_Lq = 0, C_Lde = -0.36</description>
        <product>
          <property> aero/qbar-psf </property>
          <property> metrics/Sw-sqft </property>
          <sum>
            <product>
              <difference> <value> 1 </value> <property> aero/aerosonde/sigma </property> </difference>
              <property> aero/aerosonde/CL-linear </property>
            </product>
            <!-- sigma 2 sign(alpha) sin^2(alpha) cos(alpha) = sigma 2 |sin(alpha)| sin(alpha) cos(alpha) -->
            <product>
              <property> aero/aerosonde/sigma </property>
              <value> 2 </value>
              <abs> <sin> <property> aero/alpha-rad </property> </sin> </abs>
              <sin> <property> aero/alpha-rad </property> </sin>
              <cos> <property> aero/alpha-rad </property> </cos>
            </product>
            <product> <value> -0.36 </value> <property> fcs/aerosonde/elevator-pos-rad </property> </product>
          </sum>
        </product>
      </function>
    </axis>
    <axis name="DRAG">
      <function name="aero/force/drag">
        <description>Drag: C_Dp = 0.0437 and the induced drag at e = 0.9, AR = b^2 / S (C_Dq = C_Dde = 0)</description>
        <product>
          <property> aero/qbar-psf </property>
          <property> metrics/Sw-sqft </property>
          <sum>
            <value> 0.0437 </value>
            <!-- 1 / (pi e AR) = S / (pi e b^2) = 0.55 / (pi 0.9 2.8956^2) = 0.0232004 -->
            <product> <value> 0.0232004 </value> <pow> <property> aero/aerosonde/CL-linear </property> <value> 2 </value> </pow> </product>
          </sum>
        </product>
      </function>
    </axis>
    <axis name="SIDE">
      <function name="aero/force/side">
        <description>Side force: C_Yb = -0.98, C_Ydr = -0.17 (C_Yp = C_Yr = C_Yda = 0)</description>
        <product>
          <property> aero/qbar-psf </property>
          <property> metrics/Sw-sqft </property>
          <sum>
            <product> <value> -0.98 </value> <property> aero/beta-rad </property> </product>
            <product> <value> -0.17 </value> <property> fcs/aerosonde/rudder-pos-rad </property> </product>
          </sum>
        </product>
      </function>
    </axis>
    <axis name="ROLL">
      <function name="aero/moment/roll">
        <description>Roll: C_lb = -0.12, C_lp = -0.26, C_lr = 0.14, C_lda = 0.08, C_ldr = 0.105</description>
        <product>
          <property> aero/qbar-psf </property>
          <property> metrics/Sw-sqft </property>
          <property> metrics/bw-ft </property>
          <sum>
            <product> <value> -0.12 </value> <property> aero/beta-rad </property> </product>
            <product> <value> -0.26 </value> <property> aero/bi2vel </property> <property> velocities/p-aero-rad_sec </property> </product>
            <product> <value> 0.14 </value> <property> aero/bi2vel </property> <property> velocities/r-aero-rad_sec </property> </product>
            <product> <value> 0.08 </value> <property> fcs/aerosonde/aileron-pos-rad </property> </product>
            <product> <value> 0.105 </value> <property> fcs/aerosonde/rudder-pos-rad </property> </product>
          </sum>
        </product>
      </function>
    </axis>
    <axis name="PITCH">
      <function name="aero/moment/pitch">
        <description>Pitch: C_m0 = -0.02338, C_ma = -0.38, C_mq = -3.6, C_mde = -0.5</description>
        <product>
          <property> aero/qbar-psf </property>
          <property> metrics/Sw-sqft </property>
          <property> metrics/cbarw-ft </property>
          <sum>
            <value> -0.02338 </value>
            <product> <value> -0.38 </value> <property> aero/alpha-rad </property> </product>
            <product> <value> -3.6 </value> <property> aero/ci2vel </property> <property> velocities/q-aero-rad_sec </property> </product>
            <product> <value> -0.5 </value> <property> fcs/aerosonde/elevator-pos-rad </property> </product>
          </sum>
        </product>
      </function>
    </axis>
    <axis name="YAW">
      <function name="aero/moment/yaw">
        <description>Yaw: C_nb = 0.25, C_np = 0.022, C_nr = -0.35, C_nda = 0.06, C_ndr = -0.032</description>
        <product>
          <property> aero/qbar-psf </property>
          <property> metrics/Sw-sqft </property>
          <property> metrics/bw-ft </property>
          <sum>
            <product> <value> 0.25 </value> <property> aero/beta-rad </property> </product>
            <product> <value> 0.022 </value> <property> aero/bi2vel </property> <property> velocities/p-aero-rad_sec </property> </product>
            <product> <value> -0.35 </value> <property> aero/bi2vel </property> <property> velocities/r-aero-rad_sec </property> </product>
            <product> <value> 0.06 </value> <property> fcs/aerosonde/aileron-pos-rad </property> </product>
            <product> <value> -0.032 </value> <property> fcs/aerosonde/rudder-pos-rad </property> </product>
          </sum>
        </product>
      </function>
    </axis>
  </aerodynamics>
</fdm_config>
