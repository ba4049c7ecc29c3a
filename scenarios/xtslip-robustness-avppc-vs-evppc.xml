<scenario name="xtslip-robustness-avppc-vs-evppc">
  <description>[P1] 3.2.3 and Fig. 10: robustness (Definition 1) of XTSLIP VPPC-LQR with approximate against exact VPPC (mu 0.29, r_VPP 0.05 m, no damping), searched at a coarse resolution so that it runs in the tests</description>
  <model type="xtslip"/>
  <control>
    <leg_placement><vbla mu="0.29"/></leg_placement>
    <hip_torque><vppc r_vpp="0.05" gamma="0"/></hip_torque>
    <vpp_adaptation><lqr/></vpp_adaptation>
    <height><rest_length_at_mlc apex_height="1.125"/></height>
  </control>
  <initial><apex height="1.125"/></initial>
  <simulate hops="1"/>
  <analysis>
    <stability/>
    <robustness vx_step="1" vx_tolerance="0.2" phi_step="15deg" phi_tolerance="3deg"
                phidot_step="40deg/s" phidot_tolerance="10deg/s"/>
  </analysis>
  <compare>
    <variant name="aVPPC"/>
    <variant name="eVPPC">
      <control><hip_torque><evppc r_vpp="0.05" gamma="0"/></hip_torque></control>
    </variant>
  </compare>
  <!-- [P1] 3.2.3: "aVPPC has the same eigenvalues and similar robustness as the exact
       controller"; "strict implementation of VPPC only results in a slight increase
       of the robustness". Measured at this resolution (SI; rad, rad/s): lambda_max
       0.6724 (aVPPC) and 0.6788 (eVPPC); aVPPC dvx_max 2.62 m/s, dphi_max 0.622
       (35.6 deg), dphidot_max 2.27 (130 deg/s); eVPPC 1.88 m/s, 1.014 (58.1 deg),
       1.57 (90 deg/s). Bounds: the search tolerance either side. -->
  <expect>
    <near variant="aVPPC" metric="lambda_max" value="0.6724" tolerance="2e-3"/>
    <near variant="eVPPC" metric="lambda_max" value="0.6788" tolerance="2e-3"/>
    <near variant="aVPPC" metric="dvx_max" value="2.62" tolerance="0.2"/>
    <near variant="eVPPC" metric="dvx_max" value="1.88" tolerance="0.2"/>
    <near variant="aVPPC" metric="dphi_max" value="0.622" tolerance="0.053"/>
    <near variant="eVPPC" metric="dphi_max" value="1.014" tolerance="0.053"/>
    <near variant="aVPPC" metric="dphidot_max" value="2.27" tolerance="0.175"/>
    <near variant="eVPPC" metric="dphidot_max" value="1.57" tolerance="0.175"/>
  </expect>
</scenario>
