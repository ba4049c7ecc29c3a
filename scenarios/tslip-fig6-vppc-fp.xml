<scenario name="tslip-fig6-vppc-fp">
  <description>[P1] Fig. 6: TSLIP, VPPC-FP (mu 0.36, r_VPP 0.08 m), apex perturbation [2 m/s, 20 deg, 50 deg/s]</description>
  <model type="tslip">
    <trunk mass="80" inertia="10.5" hip_to_com="0.075"/>
    <leg rest_length="1" relative_stiffness="20" damping_ratio="0"/>
    <gravity g="9.81"/>
  </model>
  <control>
    <leg_placement><vbla mu="0.36"/></leg_placement>
    <hip_torque><vppc r_vpp="0.08" gamma="0"/></hip_torque>
    <vpp_adaptation><fixed/></vpp_adaptation>
    <height><rest_length_at_mlc apex_height="1.125"/></height>
  </control>
  <initial><apex height="1.125" vx="2" trunk_angle="110deg" trunk_rate="50deg/s"/></initial>
  <simulate hops="1000" max_time="150" accuracy="1e-8"/>
  <output trajectory_interval="0.005" plots="true"/>
</scenario>
