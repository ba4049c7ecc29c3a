<scenario name="s">
<sweep metrics="hops">
<parameter path="initial/apex@trunk_rate" from="0" to="10deg/s" steps="2"/>
</sweep>
<control><leg_placement><vbla/></leg_placement><hip_torque><none/></hip_torque></control>
</scenario>
