<?xml version="1.0"?>
<!-- Open play when neither side is on top: one robot contests the ball, a balanced shape around it. -->
<play name="midfield" attribute="stalemate" applicable="play_on" score="3" timeout="30">
  <state name="contest">
    <match mode="always">
      <goalie task="keeper" x="-14" y="0"/>
      <group priority="1">
        <role name="striker" task="attacker" relative="ball" x="-0.2" y="0"/>
      </group>
      <group priority="2">
        <role name="cover" task="midfielder" relative="ball" x="-2.5" y="0"/>
        <role name="support_left" task="attacker" relative="ball" x="-1" y="3"/>
        <role name="support_right" task="attacker" relative="ball" x="-1" y="-3"/>
      </group>
      <group priority="3">
        <role name="back_left" task="defender" relative="ball-x" x="-7" y="3" min-x="-12" max-x="-1"/>
        <role name="back_right" task="defender" relative="ball-x" x="-7" y="-3" min-x="-12" max-x="-1"/>
        <role name="stopper" task="defender" relative="ball-x" x="-9" y="0" min-x="-12" max-x="-3"/>
      </group>
      <group priority="4">
        <role name="wing_left" task="midfielder" relative="ball-x" x="0" y="6"/>
        <role name="wing_right" task="midfielder" relative="ball-x" x="0" y="-6"/>
        <role name="forward" task="attacker" relative="ball-x" x="3" y="0" max-x="12"/>
      </group>
    </match>
    <!-- The game state turned: give the playbook the choice again. -->
    <switch to="fail" when="not state_stalemate" after="1"/>
  </state>
</play>
