<scenario name="xtslip-fig12-damping-robustness">
  <description>[P1] Fig. 12(b-d): robustness (Definition 1) of XTSLIP with aVPPC-LQR, eVPPC-LQR and VPPC-FP (aVPPC) over the leg damping ratio (mu 0.27, r_VPP 0.05 m)</description>
  <model type="xtslip"/>
  <control>
    <leg_placement><vbla mu="0.27"/></leg_placement>
    <hip_torque><vppc r_vpp="0.05" gamma="0"/></hip_torque>
    <vpp_adaptation><lqr/></vpp_adaptation>
    <height><rest_length_at_mlc apex_height="1.125"/></height>
  </control>
  <initial><apex height="1.125"/></initial>
  <simulate engine="native"/>
  <analysis><stability/><robustness/></analysis>
  <compare>
    <variant name="avppc"/>
    <variant name="evppc">
      <control><hip_torque><evppc r_vpp="0.05" gamma="0"/></hip_torque></control>
    </variant>
    <variant name="fp">
      <control><vpp_adaptation><fixed/></vpp_adaptation></control>
    </variant>
  </compare>
  <sweep metrics="lambda_max dvx_max dphi_max dphidot_max">
    <parameter path="model/leg@damping_ratio" values="0 0.05 0.1 0.15 0.2"/>
  </sweep>
</scenario>
