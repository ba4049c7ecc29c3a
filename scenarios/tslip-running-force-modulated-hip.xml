<scenario name="tslip-running-force-modulated-hip">
  <description>[P2] III, TSLIP running (Table I, VBLA mu 0.43, no height control) from VPPC's periodic apex at 3 m/s with the leg-force-modulated hip ([P2] eq. 9: k0 250 N m/rad, rest angles 0, no damping)</description>
  <model type="tslip">
    <trunk mass="80" inertia="4.58" hip_to_com="0.1"/>
    <leg rest_length="1" stiffness="16000"/>
  </model>
  <control>
    <leg_placement><vbla mu="0.43"/></leg_placement>
    <hip_torque><force_modulated_hip k1="250" k2="250" psi1="0" psi2="0" damping="0"/></hip_torque>
    <height><none/></height>
  </control>
  <initial><apex height="1.115106068" vx="3" trunk_angle="90deg" trunk_rate="-0.093538685rad/s"/></initial>
  <simulate hops="30" max_time="30" accuracy="1e-10"/>
  <output trajectory_interval="0.002" plots="true"/>
  <analysis fixed_point="1.1 90deg 3 0"><stability hold="vx" exclude_neutral="true"/><vpp_estimate/></analysis>
  <!-- Measured (accuracy 1e-10, 30 hops): a periodic gait at 3 m/s with lambda_max
       0.9890 (neutral eigenvalue set aside); the ground forces pass within 0.26 mm RMS of
       a VPP 0.0847 m above the CoM, closer and more focused than the passive hips. -->
  <expect outcome="completed">
    <near metric="lambda_max" value="0.98900" tolerance="1e-3"/>
    <near metric="vpp.r_vpp" value="0.0847" tolerance="1e-3"/>
    <less metric="vpp.rms_miss" than="1e-3"/>
  </expect>
</scenario>
