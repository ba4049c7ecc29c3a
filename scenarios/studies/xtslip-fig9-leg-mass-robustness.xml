<scenario name="xtslip-fig9-leg-mass-robustness">
  <description>[P1] Fig. 9: stability and robustness (Definition 1) of XTSLIP with VPPC-LQR (aVPPC) over the leg mass ratio p (mu 0.29, r_VPP 0.05 m, no damping)</description>
  <model type="xtslip" leg_mass_ratio="0.325"/>
  <control>
    <leg_placement><vbla mu="0.29"/></leg_placement>
    <hip_torque><vppc r_vpp="0.05" gamma="0"/></hip_torque>
    <vpp_adaptation><lqr/></vpp_adaptation>
    <height><rest_length_at_mlc apex_height="1.125"/></height>
  </control>
  <initial><apex height="1.125"/></initial>
  <simulate engine="native"/>
  <analysis><stability/><robustness/></analysis>
  <sweep metrics="lambda_max dvx_max dphi_max dphidot_max">
    <parameter path="model@leg_mass_ratio" values="0.05 0.1 0.15 0.2 0.25 0.325"/>
  </sweep>
</scenario>
