<scenario name="s">
<compare><variant name="v"><set path="@name" value="a&#9;b"/></variant>
<variant name="a&#27;[2J"/></compare>
<control><leg_placement><vbla/></leg_placement><hip_torque><none/></hip_torque></control>
</scenario>
