<?xml version="1.0"?>
<!-- Set play: our corner kick. The taker at the ball, three robots in front of the goal. -->
<play name="corner" attribute="attack" applicable="our_corner" score="10" timeout="20">
  <state name="take">
    <match mode="once">
      <goalie task="keeper" x="-14" y="0"/>
      <group priority="1">
        <role name="taker" task="attacker" relative="ball" x="-0.25" y="0" />
      </group>
      <group priority="2">
        <role name="near_post" task="attacker" x="13" y="1.5"/>
        <role name="far_post" task="attacker" x="13" y="-1.5"/>
        <role name="penalty_spot" task="attacker" x="11" y="0"/>
      </group>
      <group priority="3">
        <role name="edge" task="midfielder" x="9" y="0"/>
        <role name="midfield" task="midfielder" x="3" y="0"/>
        <role name="stopper" task="defender" x="-3" y="0"/>
        <role name="back_left" task="defender" x="-7" y="3"/>
        <role name="back_right" task="defender" x="-7" y="-3"/>
        <role name="sweeper" task="defender" x="-10" y="0"/>
      </group>
    </match>
    <switch to="succeed" when="play_on"/>
  </state>
</play>
