<scenario name="xtslip-fig12-damping">
  <description>[P1] Fig. 12(a): lambda_max of XTSLIP with aVPPC-LQR, eVPPC-LQR and VPPC-FP (aVPPC) over the leg damping ratio (mu 0.27, r_VPP 0.05 m, k~ = 20)</description>
  <model type="xtslip"/>
  <control>
    <leg_placement><vbla mu="0.27"/></leg_placement>
    <hip_torque><vppc r_vpp="0.05" gamma="0"/></hip_torque>
    <vpp_adaptation><lqr/></vpp_adaptation>
    <height><rest_length_at_mlc apex_height="1.125"/></height>
  </control>
  <initial><apex height="1.125"/></initial>
  <analysis><stability/></analysis>
  <!-- The three curves of Fig. 12: each variant is swept over the same damping ratios. -->
  <compare>
    <variant name="avppc"/>
    <variant name="evppc">
      <control><hip_torque><evppc r_vpp="0.05" gamma="0"/></hip_torque></control>
    </variant>
    <variant name="fp">
      <control><vpp_adaptation><fixed/></vpp_adaptation></control>
    </variant>
  </compare>
  <sweep metrics="lambda_max">
    <parameter path="model/leg@damping_ratio" values="0 0.05 0.1 0.15 0.2 0.3"/>
  </sweep>
  <!-- Measured (the three former one-variant files): lambda_max 0.5814 (aVPPC), 0.5889
       (eVPPC), 0.8045 (FP) without damping and 0.6792, 0.677, 0.7609 at damping ratio 0.2;
       at 0.3 the dead-beat height law finds no reachable rest length at the first MLC,
       the stance comes to rest and the point records its failure. -->
  <expect>
    <near variant="avppc" metric="lambda_max" at="model/leg@damping_ratio=0" value="0.5814" tolerance="2e-3"/>
    <near variant="avppc" metric="lambda_max" at="model/leg@damping_ratio=0.2" value="0.6792" tolerance="2e-3"/>
    <near variant="evppc" metric="lambda_max" at="model/leg@damping_ratio=0" value="0.5889" tolerance="2e-3"/>
    <near variant="evppc" metric="lambda_max" at="model/leg@damping_ratio=0.2" value="0.677" tolerance="2e-3"/>
    <near variant="fp" metric="lambda_max" at="model/leg@damping_ratio=0" value="0.8045" tolerance="2e-3"/>
    <near variant="fp" metric="lambda_max" at="model/leg@damping_ratio=0.2" value="0.7609" tolerance="2e-3"/>
  </expect>
</scenario>
