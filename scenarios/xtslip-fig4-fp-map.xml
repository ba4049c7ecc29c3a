<scenario name="xtslip-fig4-fp-map">
  <description>[P1] Fig. 4 (right, k~ = 20, no damping): lambda_max of XTSLIP with VPPC-FP (aVPPC) over mu x r_VPP, dead-beat height control at 1.125 m, flight PD on the leg</description>
  <model type="xtslip"/>
  <control>
    <leg_placement><vbla mu="0.27"/></leg_placement>
    <hip_torque><vppc r_vpp="0.05" gamma="0"/></hip_torque>
    <vpp_adaptation><fixed/></vpp_adaptation>
    <height><rest_length_at_mlc apex_height="1.125"/></height>
  </control>
  <initial><apex height="1.125"/></initial>
  <simulate engine="native"/>
  <analysis><stability/></analysis>
  <sweep metrics="lambda_max">
    <parameter path="control/leg_placement/vbla@mu" from="0.22" to="0.34" steps="7"/>
    <parameter path="control/hip_torque/vppc@r_vpp" values="0.02 0.05 0.08 0.12"/>
  </sweep>
  <!-- [P1] 3.2.2: the stable VPPC-FP region of XTSLIP is smaller than TSLIP's, with
       smaller eigenvalues; the best mu is about 0.27. Measured: stable only around
       mu 0.26-0.28 (and mu 0.24 for r_VPP >= 0.08 m), lambda_max down to 0.779 at mu
       0.28 (TSLIP's best is 0.963); unstable at mu 0.22 and from 0.32 on. -->
  <expect>
    <near metric="lambda_max" at="control/leg_placement/vbla@mu=0.28 control/hip_torque/vppc@r_vpp=0.05" value="0.8031" tolerance="2e-3"/>
    <less metric="lambda_max" at="control/leg_placement/vbla@mu=0.26 control/hip_torque/vppc@r_vpp=0.02" than="1"/>
    <greater metric="lambda_max" at="control/leg_placement/vbla@mu=0.22 control/hip_torque/vppc@r_vpp=0.05" than="1.05"/>
    <greater metric="lambda_max" at="control/leg_placement/vbla@mu=0.34 control/hip_torque/vppc@r_vpp=0.05" than="1.2"/>
  </expect>
</scenario>
