<scenario name="lab-trunk-pd-sweep">
  <description>The example plugin law over its gains: how fast the trunk settles upright from a pitched start (5 % of the initial deviation, at apexes) and where it ends after 20 hops, per kp and kd (docs/plugins.md)</description>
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
  <simulate hops="20" max_time="30" accuracy="1e-8" engine="native"/>
  <sweep metrics="settling_time.trunk_angle final_apex.phi">
    <parameter path="control/hip_torque/lab.trunk_pd@kp" values="500 1000 2000 4000"/>
    <parameter path="control/hip_torque/lab.trunk_pd@kd" values="100 300"/>
  </sweep>
</scenario>
