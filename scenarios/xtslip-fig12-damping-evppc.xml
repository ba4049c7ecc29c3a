<scenario name="xtslip-fig12-damping-evppc">
  <description>[P1] Fig. 12(a): lambda_max of XTSLIP with VPPC-LQR with eVPPC over the leg damping ratio (mu 0.27, r_VPP 0.05 m, k~ = 20)</description>
  <model type="xtslip"/>
  <control>
    <leg_placement><vbla mu="0.27"/></leg_placement>
    <hip_torque><evppc r_vpp="0.05" gamma="0"/></hip_torque>
    <vpp_adaptation><lqr/></vpp_adaptation>
    <height><rest_length_at_mlc apex_height="1.125"/></height>
  </control>
  <initial><apex height="1.125"/></initial>
  <analysis><stability/></analysis>
  <sweep metrics="lambda_max">
    <parameter path="model/leg@damping_ratio" values="0 0.05 0.1 0.15 0.2 0.3"/>
  </sweep>
  <!-- Measured: lambda_max 0.5889 without damping and 0.677 at damping ratio 0.2;
       at 0.3 the dead-beat height law finds no reachable rest length at the first
       MLC, the stance comes to rest and the point records its failure. -->
  <expect>
    <near metric="lambda_max" at="model/leg@damping_ratio=0" value="0.5889" tolerance="2e-3"/>
    <near metric="lambda_max" at="model/leg@damping_ratio=0.2" value="0.677" tolerance="2e-3"/>
  </expect>
</scenario>
