<?xml version="1.0"?>
<!-- Open play going forward: the nearest robot takes the ball, two support it, the rest hold a shape that
     follows the ball up the field. Format: docs/strategy.md. -->
<play name="attack" attribute="attack" applicable="play_on" score="5" timeout="40">
  <state name="push">
    <match mode="always">
      <goalie task="keeper" x="-14" y="0"/>
      <group priority="1">
        <role name="striker" task="attacker" relative="ball" x="-0.2" y="0"/>
      </group>
      <group priority="2">
        <role name="support_left" task="attacker" relative="ball" x="-2" y="2.5"/>
        <role name="support_right" task="attacker" relative="ball" x="-2" y="-2.5"/>
      </group>
      <group priority="3">
        <role name="stopper" task="defender" relative="ball-x" x="-7" y="0" min-x="-11" max-x="2"/>
        <role name="wing_left" task="midfielder" relative="ball-x" x="-1" y="6" max-x="12"/>
        <role name="wing_right" task="midfielder" relative="ball-x" x="-1" y="-6" max-x="12"/>
      </group>
      <group priority="4">
        <role name="back_left" task="defender" relative="ball-x" x="-9" y="3" min-x="-12" max-x="-2"/>
        <role name="back_right" task="defender" relative="ball-x" x="-9" y="-3" min-x="-12" max-x="-2"/>
        <role name="midfield" task="midfielder" relative="ball-x" x="-4" y="0" max-x="8"/>
        <role name="forward" task="attacker" relative="ball-x" x="2" y="0" min-x="-2" max-x="12"/>
      </group>
    </match>
    <!-- Possession lost for a while: give the playbook a chance to choose again. -->
    <switch to="fail" when="their_possession" after="2"/>
    <!-- The game state turned: give the playbook the choice again. -->
    <switch to="fail" when="not state_attack" after="1"/>
  </state>
</play>
