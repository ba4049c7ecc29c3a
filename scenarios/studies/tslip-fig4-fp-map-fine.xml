<scenario name="tslip-fig4-fp-map-fine">
  <description>[P1] Fig. 4 (left, k~ = 20) and Fig. 5(a) at a finer resolution (61 x 19): lambda_max of TSLIP with VPPC-FP over mu x r_VPP, with dead-beat height control at 1.125 m</description>
  <model type="tslip">
    <trunk mass="80" inertia="10.5" hip_to_com="0.075"/>
    <leg rest_length="1" relative_stiffness="20" damping_ratio="0"/>
  </model>
  <control>
    <leg_placement><vbla mu="0.36"/></leg_placement>
    <hip_torque><vppc r_vpp="0.08" gamma="0"/></hip_torque>
    <vpp_adaptation><fixed/></vpp_adaptation>
    <height><rest_length_at_mlc apex_height="1.125"/></height>
  </control>
  <initial><apex height="1.125"/></initial>
  <simulate engine="native"/>
  <analysis><stability/></analysis>
  <sweep metrics="lambda_max">
    <parameter path="control/leg_placement/vbla@mu" from="0.20" to="0.50" steps="61"/>
    <parameter path="control/hip_torque/vppc@r_vpp" from="0.02" to="0.20" steps="19"/>
  </sweep>
</scenario>
