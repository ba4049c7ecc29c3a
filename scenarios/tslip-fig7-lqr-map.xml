<scenario name="tslip-fig7-lqr-map">
  <description>[P1] Fig. 7(a): lambda_max of TSLIP with VPPC-LQR (W = diag(8, 1, 1), R = 0) over mu x r_VPP, the closed-loop apex map with the gain designed at each point</description>
  <model type="tslip">
    <trunk mass="80" inertia="10.5" hip_to_com="0.075"/>
    <leg rest_length="1" relative_stiffness="20" damping_ratio="0"/>
  </model>
  <control>
    <leg_placement><vbla mu="0.36"/></leg_placement>
    <hip_torque><vppc r_vpp="0.08" gamma="0"/></hip_torque>
    <vpp_adaptation><lqr weights="8 1 1" r="0"/></vpp_adaptation>
    <height><rest_length_at_mlc apex_height="1.125"/></height>
  </control>
  <initial><apex height="1.125"/></initial>
  <simulate engine="native"/>
  <analysis><stability/></analysis>
  <sweep metrics="lambda_max">
    <parameter path="control/leg_placement/vbla@mu" from="0.20" to="0.50" steps="16"/>
    <parameter path="control/hip_torque/vppc@r_vpp" values="0.02 0.05 0.08 0.12 0.20"/>
  </sweep>
  <!-- [P1] 3.1.2: "Using VPPC-LQR, periodic hopping motions with nominal hopping
       height can be stabilized everywhere in the parameter space previously
       considered in figure 4", with lower lambda_max than VPPC-FP. Measured: every
       point stable, lambda_max from 0.325 (mu 0.20) to 0.940 (mu 0.38). -->
  <expect>
    <less metric="lambda_max" at="all" than="1"/>
    <near metric="lambda_max" at="control/leg_placement/vbla@mu=0.36 control/hip_torque/vppc@r_vpp=0.08" value="0.92977" tolerance="1e-3"/>
    <less metric="lambda_max" at="control/leg_placement/vbla@mu=0.2 control/hip_torque/vppc@r_vpp=0.08" than="0.4"/>
  </expect>
</scenario>
