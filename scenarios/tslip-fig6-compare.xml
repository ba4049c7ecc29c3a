<scenario name="tslip-fig6-compare">
  <description>[P1] Fig. 6: TSLIP after the apex perturbation [2 m/s, 20 deg, 50 deg/s], r_VPP 0.08 m: VPPC-FP (mu 0.36) against VPPC-LQR (mu 0.36 and mu 0.25, W = diag(8, 1, 1), R = 0)</description>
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
  <analysis><stability/></analysis>
  <compare>
    <variant name="VPPC-FP mu 0.36"/>
    <variant name="VPPC-LQR mu 0.36">
      <control><vpp_adaptation><lqr weights="8 1 1" r="0"/></vpp_adaptation></control>
    </variant>
    <variant name="VPPC-LQR mu 0.25">
      <control><vpp_adaptation><lqr weights="8 1 1" r="0"/></vpp_adaptation></control>
      <set path="control/leg_placement/vbla@mu" value="0.25"/>
    </variant>
  </compare>
  <!-- [P1] 3.1: VPPC-FP needs more than 95 s to reject 95 % of the trunk
       perturbation; VPPC-LQR about 7.5 s at mu 0.36 and under 2 s at mu 0.25.
       Measured (accuracy 1e-8, apex samples, 5 % band): FP 105.7 s; LQR mu
       0.36 10.2 s (vx 16.9 s); LQR mu 0.25 1.62 s (vx 2.13 s). lambda_max from
       the stability analysis at 1e-10: 0.98309, 0.92977, 0.45072. The bounds
       bracket the measured values by about two hops (one hop is 0.51 s). -->
  <expect outcome="time_limit">
    <settling_time variant="VPPC-FP mu 0.36" signal="trunk_angle" above="95" below="110"/>
    <near variant="VPPC-FP mu 0.36" metric="lambda_max" value="0.98309" tolerance="1e-3"/>
    <settling_time variant="VPPC-LQR mu 0.36" signal="trunk_angle" above="9" below="11.5"/>
    <settling_time variant="VPPC-LQR mu 0.36" signal="vx" above="15.5" below="18"/>
    <near variant="VPPC-LQR mu 0.36" metric="lambda_max" value="0.92977" tolerance="1e-3"/>
    <settling_time variant="VPPC-LQR mu 0.25" signal="trunk_angle" above="0.5" below="2"/>
    <settling_time variant="VPPC-LQR mu 0.25" signal="vx" above="1" below="3"/>
    <near variant="VPPC-LQR mu 0.25" metric="lambda_max" value="0.45072" tolerance="1e-3"/>
  </expect>
</scenario>
