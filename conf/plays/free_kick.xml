<?xml version="1.0"?>
<!-- Set play: our free kick or goal kick. The taker at the ball, two short options, the shape behind. -->
<play name="free_kick" attribute="attack" applicable="our_free_kick or our_goal_kick" score="10" timeout="20">
  <state name="take">
    <match mode="once">
      <goalie task="keeper" x="-14" y="0"/>
      <group priority="1">
        <role name="taker" task="attacker" relative="ball" x="-0.25" y="0"/>
      </group>
      <group priority="2">
        <role name="option_left" task="attacker" relative="ball" x="2" y="3"/>
        <role name="option_right" task="attacker" relative="ball" x="2" y="-3"/>
      </group>
      <group priority="3">
        <role name="forward" task="attacker" relative="ball-x" x="5" y="0" max-x="12"/>
        <role name="midfield" task="midfielder" relative="ball-x" x="-2" y="0"/>
        <role name="wing_left" task="midfielder" relative="ball-x" x="1" y="6"/>
        <role name="wing_right" task="midfielder" relative="ball-x" x="1" y="-6"/>
        <role name="stopper" task="defender" x="-8" y="0"/>
        <role name="back_left" task="defender" x="-10" y="3"/>
        <role name="back_right" task="defender" x="-10" y="-3"/>
      </group>
    </match>
    <switch to="succeed" when="play_on"/>
  </state>
</play>
