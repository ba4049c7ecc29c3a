<scenario name="tslip-hop-in-place">
  <description>Vertical hopping in place at the 1.125 m apex, VPPC-FP (mu 0.36, r_VPP 0.08 m): the fixed point S* = [1.125, 90 deg, 0, 0]</description>
  <model type="tslip">
    <trunk mass="80" inertia="10.5" hip_to_com="0.075"/>
    <leg rest_length="1" relative_stiffness="20"/>
  </model>
  <control>
    <leg_placement><vbla mu="0.36"/></leg_placement>
    <hip_torque><vppc r_vpp="0.08"/></hip_torque>
    <height><rest_length_at_mlc apex_height="1.125"/></height>
  </control>
  <initial><apex height="1.125" vx="0" trunk_angle="90deg" trunk_rate="0"/></initial>
  <simulate hops="20" max_time="30" accuracy="1e-8"/>
  <!-- The fixed point maps to itself: by symmetry phi, vx and phidot stay exactly at
       S* (measured |error| ~ 1e-15); the apex height is held by dead-beat height
       control to the integration accuracy (measured 6e-9 m after 20 hops). -->
  <expect outcome="completed">
    <near metric="final_apex.y" value="1.125" tolerance="1e-6"/>
    <near metric="final_apex.phi" value="1.5707963267948966" tolerance="1e-9"/>
    <near metric="final_apex.vx" value="0" tolerance="1e-9"/>
    <near metric="final_apex.phidot" value="0" tolerance="1e-9"/>
    <near metric="hops" value="20" tolerance="0"/>
  </expect>
</scenario>
