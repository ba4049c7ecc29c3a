<scenario name="tslip-running-hip-springs">
  <description>[P2] III: TSLIP running at 3 m/s (Table I, VBLA mu 0.43, no height control) with four hip controls from the same apex: VPPC (r_VPP 0.08 m), compliant hip type 1 (overlap: 300 N m/rad, psi1 = -psi2 = -5 deg, d 0.5), type 2 (dead zone: 350 N m/rad, psi1 = -psi2 = 2 deg, d 0.5) and force-modulated hip (k0 250 N m/rad, rest angles 0, no damping)</description>
  <model type="tslip">
    <trunk mass="80" inertia="4.58" hip_to_com="0.1"/>
    <leg rest_length="1" stiffness="16000"/>
  </model>
  <control>
    <leg_placement><vbla mu="0.43"/></leg_placement>
    <hip_torque><vppc r_vpp="0.08" gamma="0"/></hip_torque>
    <height><none/></height>
  </control>
  <initial><apex height="1.115106068" vx="3" trunk_angle="90deg" trunk_rate="-0.093538685rad/s"/></initial>
  <simulate hops="30" max_time="30" accuracy="1e-10"/>
  <output trajectory_interval="0.002" plots="true"/>
  <analysis fixed_point="1.1 90deg 3 0"><stability hold="vx" exclude_neutral="true"/><vpp_estimate/></analysis>
  <compare>
    <variant name="VPPC"/>
    <variant name="compliant hip type 1">
      <control><hip_torque><compliant_hip k1="300" k2="300" psi1="-5deg" psi2="5deg" damping="0.5"/></hip_torque></control>
    </variant>
    <variant name="compliant hip type 2">
      <control><hip_torque><compliant_hip k1="350" k2="350" psi1="2deg" psi2="-2deg" damping="0.5"/></hip_torque></control>
    </variant>
    <variant name="force-modulated hip">
      <control><hip_torque><force_modulated_hip k1="250" k2="250" psi1="0" psi2="0" damping="0"/></hip_torque></control>
    </variant>
  </compare>
  <!-- Measured (accuracy 1e-10, 30 hops from VPPC's periodic apex at 3 m/s):
       VPPC: periodic, lambda_max 0.9907 (neutral eigenvalue set aside), VPP 0.0800 m.
       Force-modulated hip: periodic at 3 m/s, lambda_max 0.9890, VPP 0.0847 m with the
       lines within 0.26 mm RMS ([P2]: a smaller, more focused VPP than the passive hips).
       Passive hips: no periodic gait at 3 m/s, the speed drifts by +0.0063 (type 1) and
       +0.0058 m/s (type 2) per hop (3.23 and 3.18 m/s after 30 hops); VPP 0.238 m and
       0.123 m above the CoM ([P2] Fig. 5: 34 cm and 16.6 cm), lines 0.3 m RMS apart. -->
  <expect outcome="completed">
    <near variant="VPPC" metric="lambda_max" value="0.99066" tolerance="1e-3"/>
    <near variant="VPPC" metric="vpp.r_vpp" value="0.08" tolerance="1e-3"/>
    <near variant="force-modulated hip" metric="lambda_max" value="0.98900" tolerance="1e-3"/>
    <near variant="force-modulated hip" metric="vpp.r_vpp" value="0.0847" tolerance="1e-3"/>
    <less variant="force-modulated hip" metric="vpp.rms_miss" than="1e-3"/>
    <near variant="compliant hip type 1" metric="vpp.r_vpp" value="0.2375" tolerance="0.01"/>
    <greater variant="compliant hip type 1" metric="final_apex.vx" than="3.15"/>
    <near variant="compliant hip type 2" metric="vpp.r_vpp" value="0.1228" tolerance="0.01"/>
    <greater variant="compliant hip type 2" metric="final_apex.vx" than="3.1"/>
  </expect>
</scenario>
