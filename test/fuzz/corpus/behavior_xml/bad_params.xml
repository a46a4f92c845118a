<behaviors><leaf name="w" type="walk" speed="fast" target="nan" sped="1"/><leaf type="nope"/><leaf type="probe"/></behaviors>
