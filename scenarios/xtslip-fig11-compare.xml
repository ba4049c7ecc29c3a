<scenario name="xtslip-fig11-compare">
  <description>[P1] Fig. 11: XTSLIP (Table 1, leg damping ratio 0.1) after the apex perturbation [3 m/s, 30 deg, 50 deg/s]: VPPC-FP (mu 0.27) against VPPC-LQR (mu 0.29, W = diag(0, 8, 1, 0, 1)), aVPPC with r_VPP 0.05 m, flight PD on the leg</description>
  <model type="xtslip">
    <leg relative_stiffness="20" damping_ratio="0.1"/>
  </model>
  <control>
    <leg_placement><vbla mu="0.27"/></leg_placement>
    <hip_torque><vppc r_vpp="0.05" gamma="0"/></hip_torque>
    <vpp_adaptation><fixed/></vpp_adaptation>
    <height><rest_length_at_mlc apex_height="1.125"/></height>
    <flight_hip><pd/></flight_hip>
  </control>
  <initial><apex height="1.125" vx="3" trunk_angle="120deg" trunk_rate="50deg/s"/></initial>
  <simulate hops="1000" max_time="30" accuracy="1e-8"/>
  <output trajectory_interval="0.005" plots="true"/>
  <analysis><stability/></analysis>
  <compare>
    <variant name="VPPC-FP mu 0.27"/>
    <variant name="VPPC-LQR mu 0.29">
      <control><vpp_adaptation><lqr/></vpp_adaptation></control>
      <set path="control/leg_placement/vbla@mu" value="0.29"/>
    </variant>
  </compare>
  <!-- [P1] 3.2: VPPC-LQR removes the perturbations in about 2 s, VPPC-FP within
       15 s. Measured (accuracy 1e-8, apex samples, 5 % band): FP trunk angle
       5.54 s, vx 3.56 s, trunk rate 6.04 s, lambda_max 0.808; LQR trunk angle
       3.00 s, vx 3.50 s, trunk rate 4.99 s, lambda_max 0.660. The bounds bracket
       these by about two hops (one hop is 0.5 s). -->
  <expect outcome="time_limit">
    <settling_time variant="VPPC-FP mu 0.27" signal="trunk_angle" above="4.5" below="6.6"/>
    <settling_time variant="VPPC-LQR mu 0.29" signal="trunk_angle" above="2" below="4"/>
    <settling_time variant="VPPC-LQR mu 0.29" signal="vx" above="2.5" below="4.5"/>
    <near variant="VPPC-FP mu 0.27" metric="lambda_max" value="0.8083" tolerance="1e-3"/>
    <near variant="VPPC-LQR mu 0.29" metric="lambda_max" value="0.6599" tolerance="1e-3"/>
  </expect>
</scenario>
