<scenario name="tslip-robustness-fp-vs-lqr">
  <description>[P1] Figs. 5 and 7 at one parameter point (mu 0.36, r_VPP 0.08 m): robustness of TSLIP hopping under VPPC-FP and VPPC-LQR by [P1] Definition 1, searched at a coarse resolution so that it runs in the tests</description>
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
  <simulate hops="1"/>
  <analysis>
    <stability/>
    <robustness vx_step="1" vx_tolerance="0.1" phi_step="15deg" phi_tolerance="2deg"
                phidot_step="40deg/s" phidot_tolerance="5deg/s"/>
  </analysis>
  <compare>
    <variant name="VPPC-FP"/>
    <variant name="VPPC-LQR">
      <control><vpp_adaptation><lqr weights="8 1 1" r="0"/></vpp_adaptation></control>
    </variant>
  </compare>
  <!-- [P1] 3.1: VPPC-FP is robust "only in a limited range of parameters" (Fig. 5);
       VPPC-LQR achieves "very high robustness against perturbations" (Fig. 7).
       Measured at this resolution (SI; rad, rad/s): FP dvx_max 3.56 m/s, dphi_max 0
       (lambda_max 0.983: in 100 hops a trunk deviation shrinks only to 0.18 of itself,
       never to the required tenth), dphidot_max 0.480 (27.5 deg/s); LQR dvx_max at the
       6 m/s cap, dphi_max 1.538 (88.1 deg), dphidot_max 3.62 (208 deg/s). -->
  <expect>
    <greater variant="VPPC-FP" metric="dvx_max" than="3.3"/>
    <less variant="VPPC-FP" metric="dvx_max" than="3.8"/>
    <less variant="VPPC-FP" metric="dphi_max" than="0.01"/>
    <greater variant="VPPC-FP" metric="dphidot_max" than="0.4"/>
    <less variant="VPPC-FP" metric="dphidot_max" than="0.55"/>
    <greater variant="VPPC-LQR" metric="dvx_max" than="5.99"/>
    <greater variant="VPPC-LQR" metric="dphi_max" than="1.45"/>
    <greater variant="VPPC-LQR" metric="dphidot_max" than="3.4"/>
  </expect>
</scenario>
