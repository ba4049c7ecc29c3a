<scenario name="tslip-running-compliant-hip-type2">
  <description>[P2] III, TSLIP running (Table I, VBLA mu 0.43, no height control) from VPPC's periodic apex at 3 m/s with the passive compliant hip type 2 (dead zone: 350 N m/rad, psi1 = -psi2 = 2 deg, d 0.5)</description>
  <model type="tslip">
    <trunk mass="80" inertia="4.58" hip_to_com="0.1"/>
    <leg rest_length="1" stiffness="16000"/>
  </model>
  <control>
    <leg_placement><vbla mu="0.43"/></leg_placement>
    <hip_torque><compliant_hip k1="350" k2="350" psi1="2deg" psi2="-2deg" damping="0.5"/></hip_torque>
    <height><none/></height>
  </control>
  <initial><apex height="1.115106068" vx="3" trunk_angle="90deg" trunk_rate="-0.093538685rad/s"/></initial>
  <simulate hops="30" max_time="30" accuracy="1e-10"/>
  <output trajectory_interval="0.002" plots="true"/>
  <analysis fixed_point="1.1 90deg 3 0"><stability hold="vx" exclude_neutral="true"/><vpp_estimate/></analysis>
  <!-- Measured (accuracy 1e-10, 30 hops): no periodic gait at 3 m/s, the speed gains
       +0.0058 m/s per hop; the VPP of the ground forces is 0.123 m above the CoM
       ([P2] Fig. 5: 16.6 cm). -->
  <expect outcome="completed">
    <near metric="vpp.r_vpp" value="0.1228" tolerance="0.01"/>
    <greater metric="final_apex.vx" than="3.1"/>
  </expect>
</scenario>
