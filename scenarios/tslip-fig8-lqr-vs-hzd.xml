<scenario name="tslip-fig8-lqr-vs-hzd">
  <description>[P1] Fig. 8: TSLIP after the apex perturbation [2 m/s, 20 deg, 50 deg/s]: VPPC-LQR (mu 0.36, r_VPP 0.08 m) against HZD trunk control (feedback-linearised trunk angle, kp 400 1/s^2, kd 40 1/s), same leg placement and height control</description>
  <model type="tslip">
    <trunk mass="80" inertia="10.5" hip_to_com="0.075"/>
    <leg rest_length="1" relative_stiffness="20" damping_ratio="0"/>
  </model>
  <control>
    <leg_placement><vbla mu="0.36"/></leg_placement>
    <hip_torque><vppc r_vpp="0.08" gamma="0"/></hip_torque>
    <vpp_adaptation><lqr weights="8 1 1" r="0"/></vpp_adaptation>
    <height><rest_length_at_mlc apex_height="1.125"/></height>
  </control>
  <initial><apex height="1.125" vx="2" trunk_angle="110deg" trunk_rate="50deg/s"/></initial>
  <simulate hops="1000" max_time="30" accuracy="1e-8"/>
  <output trajectory_interval="0.005" plots="true"/>
  <analysis><stability/></analysis>
  <compare>
    <variant name="VPPC-LQR"/>
    <variant name="HZD">
      <control>
        <hip_torque><hzd kp="400" kd="40"/></hip_torque>
        <vpp_adaptation><fixed/></vpp_adaptation>
      </control>
    </variant>
  </compare>
  <!-- [P1] 3.1.3: with HZD "convergence to upright position and zeroing the trunk
       angular speed is faster than VPPC-LQR with less oscillations, but the
       horizontal velocity becomes zero slightly slower". Measured (5 % band, apex
       samples): trunk angle HZD 1.08 s vs LQR 10.2 s, trunk rate 1.08 s vs 2.56 s,
       vx 24.1 s vs 16.9 s. -->
  <expect outcome="time_limit">
    <settling_time variant="HZD" signal="trunk_angle" below="1.6"/>
    <settling_time variant="HZD" signal="trunk_rate" below="1.6"/>
    <settling_time variant="HZD" signal="vx" above="22" below="26"/>
    <settling_time variant="VPPC-LQR" signal="trunk_angle" above="9" below="11.5"/>
    <settling_time variant="VPPC-LQR" signal="vx" above="15.5" below="18"/>
    <less variant="HZD" metric="lambda_max" than="1"/>
  </expect>
</scenario>
