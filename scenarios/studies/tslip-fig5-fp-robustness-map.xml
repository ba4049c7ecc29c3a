<scenario name="tslip-fig5-fp-robustness-map">
  <description>[P1] Fig. 5: stability and robustness (Definition 1) of TSLIP with VPPC-FP over mu x r_VPP on a 15 x 15 grid, at the default search resolution (0.01 m/s, 0.5 deg, 1 deg/s). Millions of hops: run it with vppsim sweep on every core (docs/reproduction.md gives the time).</description>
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
  <analysis><stability/><robustness/></analysis>
  <sweep metrics="lambda_max dvx_max dphi_max dphidot_max">
    <parameter path="control/leg_placement/vbla@mu" from="0.22" to="0.50" steps="15"/>
    <parameter path="control/hip_torque/vppc@r_vpp" from="0.02" to="0.16" steps="15"/>
  </sweep>
</scenario>
