<scenario name="tslip-fig4-fp-map">
  <description>[P1] Fig. 4 (left, k~ = 20) and Fig. 5(a): lambda_max of TSLIP with VPPC-FP over mu x r_VPP, with dead-beat height control at 1.125 m</description>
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
    <parameter path="control/leg_placement/vbla@mu" from="0.20" to="0.50" steps="16"/>
    <parameter path="control/hip_torque/vppc@r_vpp" values="0.02 0.05 0.08 0.12 0.20"/>
  </sweep>
  <!-- [P1] 3.1.1: stable VPPC-FP points have lambda_max close to 1, the best near
       r_VPP = 0.08 m, mu = 0.36 (Fig. 5). Measured: every r_VPP has its smallest
       lambda_max at mu = 0.36 (0.9973 at 0.02 m ... 0.9633 at 0.20 m); mu >= 0.38
       and mu <= 0.26 are unstable for every r_VPP. -->
  <expect>
    <near metric="lambda_max" at="control/leg_placement/vbla@mu=0.36 control/hip_torque/vppc@r_vpp=0.08" value="0.98309" tolerance="1e-3"/>
    <less metric="lambda_max" at="control/leg_placement/vbla@mu=0.36 control/hip_torque/vppc@r_vpp=0.02" than="1"/>
    <greater metric="lambda_max" at="control/leg_placement/vbla@mu=0.5 control/hip_torque/vppc@r_vpp=0.08" than="1.3"/>
    <greater metric="lambda_max" at="control/leg_placement/vbla@mu=0.2 control/hip_torque/vppc@r_vpp=0.2" than="1.1"/>
  </expect>
</scenario>
