<scenario name="tslip-running-vppc">
  <description>[P2] III.A and App. B: TSLIP running at 3 m/s ([P2] Table I: 80 kg, 4.58 kg m^2, hip 0.1 m below the CoM, k 16000 N/m, l0 1 m) with VBLA mu 0.43 and VPPC r_VPP 0.08 m, no height control: the periodic gait at vx = 3 m/s and its eigenvalues, the energy direction set aside as neutral</description>
  <model type="tslip">
    <trunk mass="80" inertia="4.58" hip_to_com="0.1"/>
    <leg rest_length="1" stiffness="16000"/>
  </model>
  <control>
    <leg_placement><vbla mu="0.43"/></leg_placement>
    <hip_torque><vppc r_vpp="0.08" gamma="0"/></hip_torque>
    <height><none/></height>
  </control>
  <initial><apex height="1.115106068" vx="3" trunk_angle="90deg" trunk_rate="-0.093538685rad/s"/></initial>
  <simulate hops="20" max_time="20" accuracy="1e-10"/>
  <output trajectory_interval="0.002" plots="true"/>
  <analysis fixed_point="1.1 90deg 3 0"><stability hold="vx" exclude_neutral="true"/><vpp_estimate/></analysis>
  <!-- Measured: S* = [1.115106 m, 90.0000 deg, 3 m/s, -0.0935 rad/s], apex map
       residual 4e-10, neutral eigenvalue 1 - 3e-10, lambda_max 0.9907 (a complex pair:
       the trunk's slow oscillation). The run starts on the gait and stays on it. -->
  <expect outcome="completed">
    <near metric="lambda_max" value="0.99066" tolerance="1e-3"/>
    <near metric="final_apex.vx" value="3" tolerance="1e-6"/>
    <near metric="final_apex.y" value="1.115106068" tolerance="1e-6"/>
    <!-- [P2] App. B on VPPC's own forces recovers its VPP: measured r_VPP 0.0800 m, the
         lines through it within 2e-15 m. -->
    <near metric="vpp.r_vpp" value="0.08" tolerance="1e-3"/>
    <less metric="vpp.rms_miss" than="1e-9"/>
  </expect>
</scenario>
