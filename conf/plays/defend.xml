<?xml version="1.0"?>
<!-- Open play under pressure: contain the ball between it and the own goal; near the goal, clear it with
     two robots at the ball. -->
<play name="defend" attribute="defense" applicable="play_on" score="5" timeout="40">
  <state name="contain">
    <match mode="always">
      <goalie task="keeper" x="-14" y="0"/>
      <group priority="1">
        <role name="interceptor" task="attacker" relative="ball" x="-0.3" y="0"/>
      </group>
      <group priority="2">
        <role name="block_centre" task="defender" relative="ball" x="-2.5" y="0" min-x="-13" />
        <role name="stopper" task="defender" x="-11" y="0"/>
      </group>
      <group priority="3">
        <role name="back_left" task="defender" x="-11" y="2.5"/>
        <role name="back_right" task="defender" x="-11" y="-2.5"/>
        <role name="mark_left" task="midfielder" relative="ball-x" x="-2" y="4" min-x="-12" max-x="4"/>
        <role name="mark_right" task="midfielder" relative="ball-x" x="-2" y="-4" min-x="-12" max-x="4"/>
      </group>
      <group priority="4">
        <role name="midfield" task="midfielder" relative="ball-x" x="3" y="0" min-x="-8" max-x="5"/>
        <role name="outlet_left" task="attacker" x="0" y="5"/>
        <role name="outlet_right" task="attacker" x="0" y="-5"/>
      </group>
    </match>
    <switch to="clear" when="ball_near_own_goal"/>
    <!-- The game state turned: give the playbook the choice again. -->
    <switch to="fail" when="not state_defense" after="1"/>
  </state>
  <state name="clear">
    <!-- Match once: the two robots that go to the ball keep going even as it moves. -->
    <match mode="once">
      <goalie task="keeper" x="-14" y="0"/>
      <group priority="1">
        <role name="interceptor" task="attacker" relative="ball" x="-0.3" y="0"/>
        <role name="second" task="attacker" relative="ball" x="-0.8" y="0.8"/>
      </group>
      <group priority="2">
        <role name="post_left" task="defender" x="-14" y="1.3"/>
        <role name="post_right" task="defender" x="-14" y="-1.3"/>
        <role name="stopper" task="defender" x="-11" y="0"/>
      </group>
      <group priority="3">
        <role name="back_left" task="defender" x="-11" y="3"/>
        <role name="back_right" task="defender" x="-11" y="-3"/>
        <role name="midfield" task="midfielder" x="-7" y="0"/>
        <role name="outlet_left" task="attacker" x="-2" y="5"/>
        <role name="outlet_right" task="attacker" x="-2" y="-5"/>
      </group>
    </match>
    <switch to="contain" when="not ball_near_own_goal" after="1"/>
    <!-- The game state turned: give the playbook the choice again. -->
    <switch to="fail" when="not state_defense" after="1"/>
  </state>
</play>
