<scenario name="xtslip-fig10-mu-robustness">
  <description>[P1] Fig. 10: stability and robustness (Definition 1) of XTSLIP with VPPC-FP (aVPPC) over mu (k~ = 20, r_VPP 0.05 m, no damping), at the default search resolution</description>
  <model type="xtslip"/>
  <control>
    <leg_placement><vbla mu="0.27"/></leg_placement>
    <hip_torque><vppc r_vpp="0.05" gamma="0"/></hip_torque>
    <vpp_adaptation><fixed/></vpp_adaptation>
    <height><rest_length_at_mlc apex_height="1.125"/></height>
  </control>
  <initial><apex height="1.125"/></initial>
  <simulate engine="native"/>
  <analysis><stability/><robustness/></analysis>
  <sweep metrics="lambda_max dvx_max dphi_max dphidot_max">
    <parameter path="control/leg_placement/vbla@mu" from="0.24" to="0.30" steps="7"/>
  </sweep>
</scenario>
