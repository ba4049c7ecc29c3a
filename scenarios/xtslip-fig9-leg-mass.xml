<scenario name="xtslip-fig9-leg-mass">
  <description>[P1] Fig. 9(a): lambda_max of VPPC-LQR (aVPPC) over the leg mass ratio p of the XTSLIP family (mu 0.29, r_VPP 0.05 m, no damping); p = 26/80 = 0.325 is Table 1's XTSLIP</description>
  <model type="xtslip" leg_mass_ratio="0.325"/>
  <control>
    <leg_placement><vbla mu="0.29"/></leg_placement>
    <hip_torque><vppc r_vpp="0.05" gamma="0"/></hip_torque>
    <vpp_adaptation><lqr/></vpp_adaptation>
    <height><rest_length_at_mlc apex_height="1.125"/></height>
  </control>
  <initial><apex height="1.125"/></initial>
  <analysis><stability/></analysis>
  <sweep metrics="lambda_max">
    <parameter path="model@leg_mass_ratio" values="0.05 0.1 0.15 0.2 0.25 0.325"/>
  </sweep>
  <!-- [P1] 3.2.1: a larger leg mass ratio slightly improves stability. Measured
       the opposite: lambda_max rises from 0.579 (p 0.05) to 0.669 (p 0.325) with the
       flight PD gains fixed. -->
  <expect>
    <near metric="lambda_max" at="model@leg_mass_ratio=0.05" value="0.5792" tolerance="2e-3"/>
    <near metric="lambda_max" at="model@leg_mass_ratio=0.325" value="0.6691" tolerance="2e-3"/>
    <less metric="lambda_max" at="all" than="1"/>
  </expect>
</scenario>
