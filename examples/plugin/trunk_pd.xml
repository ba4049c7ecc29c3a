<scenario name="lab-trunk-pd">
  <description>TSLIP hopping forward from a pitched trunk (110 deg, 50 deg/s, 1 m/s): the example plugin law lab.trunk_pd holds the trunk upright in stance (docs/plugins.md)</description>
  <plugins><require name="lab.trunk_pd"/></plugins>
  <model type="tslip">
    <trunk mass="80" inertia="10.5" hip_to_com="0.075"/>
    <leg rest_length="1" relative_stiffness="20"/>
  </model>
  <control>
    <leg_placement><vbla mu="0.36"/></leg_placement>
    <hip_torque><lab.trunk_pd kp="2000" kd="300"/></hip_torque>
    <height><rest_length_at_mlc apex_height="1.125"/></height>
  </control>
  <initial><apex height="1.125" vx="1" trunk_angle="110deg" trunk_rate="50deg/s"/></initial>
  <simulate hops="20" max_time="30" accuracy="1e-8"/>
  <!-- The law's effect: 20 deg off at the start, the trunk is upright within
       2.6e-4 rad after 20 hops (measured), and settles in the first stances
       (5 % of the initial deviation by 0.53 s). With kp = kd = 0 the same start
       falls at 0.67 s (tests/plugin_example_test.sh). -->
  <expect outcome="completed">
    <near metric="final_apex.phi" value="1.5707963267948966" tolerance="1e-3"/>
    <settling_time signal="trunk_angle" below="1"/>
  </expect>
</scenario>
