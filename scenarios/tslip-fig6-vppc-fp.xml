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
  <!-- [P1] 3.1.1: "more than 95 s are needed to reject 95% of the perturbation on phi".
       Measured here (accuracy 1e-8): trunk angle settles at 105.7 s, vx at 47.1 s, trunk
       rate at 103.7 s (apex samples, 5 % band); the bounds bracket these by a few hops
       (one hop is 0.51 s) so that a change in the dynamics fails the check. -->
  <expect outcome="time_limit">
    <settling_time signal="trunk_angle" fraction="0.05" above="95" below="110"/>
    <settling_time signal="vx" fraction="0.05" above="40" below="55"/>
    <settling_time signal="trunk_rate" fraction="0.05" above="95" below="110"/>
    <!-- Dead-beat height control holds the apex at 1.125 m throughout. -->
    <near metric="final_apex.y" value="1.125" tolerance="1e-4"/>
  </expect>
</scenario>
