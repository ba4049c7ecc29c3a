<scenario name="slip-running-fixed-angle">
  <description>Classic point-mass spring-mass running (Seyfarth et al. 2002): hip at the CoM, no hip torque, fixed angle of attack 68 deg, 80 kg, k 20 kN/m, l0 1 m; the periodic gait at 5 m/s and its eigenvalues (energy neutral)</description>
  <model type="tslip">
    <trunk mass="80" inertia="10" hip_to_com="0"/>
    <leg rest_length="1" stiffness="20000"/>
  </model>
  <control>
    <leg_placement><fixed_angle angle_of_attack="68deg"/></leg_placement>
    <hip_torque><none/></hip_torque>
    <height><none/></height>
  </control>
  <initial><apex height="0.94334644" vx="5"/></initial>
  <simulate hops="20" max_time="20" accuracy="1e-10"/>
  <output trajectory_interval="0.002" plots="true"/>
  <analysis fixed_point="1.0 90deg 5 0"><stability hold="vx" exclude_neutral="true"/></analysis>
  <!-- Measured: the gait at 5 m/s has its apex at 0.9433464 m. Eigenvalues of the
       4-D apex map: 0.0297 (the spring-mass runner's own mode: self-stable, as
       [Seyfarth 2002] finds for 68 deg and 20 kN/m), 1 - 1.3e-8 (the energy, set
       aside as neutral) and two exact 1s: the trunk of a point-mass model turns
       freely (no hip torque, hip at the CoM), so lambda_max reads 1. -->
  <expect outcome="completed">
    <near metric="final_apex.y" value="0.94334644" tolerance="1e-6"/>
    <near metric="final_apex.vx" value="5" tolerance="1e-6"/>
    <near metric="lambda_max" value="1" tolerance="1e-6"/>
  </expect>
</scenario>
