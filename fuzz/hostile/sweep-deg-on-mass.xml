<scenario name="s">
<sweep metrics="hops">
<parameter path="model/trunk@mass" values="10deg 20deg"/>
<parameter path="control/hip_torque/vppc@gamma" from="-10deg" to="10deg" steps="3"/>
</sweep>
<control><leg_placement><vbla/></leg_placement><hip_torque><vppc/></hip_torque></control>
</scenario>
