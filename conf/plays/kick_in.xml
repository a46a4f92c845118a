<?xml version="1.0"?>
<!-- Set play: our kick-in from the side line. One robot takes it, two offer themselves infield. -->
<play name="kick_in" attribute="attack" applicable="our_kick_in" score="10" timeout="20">
  <state name="take">
    <match mode="once">
      <goalie task="keeper" x="-14" y="0"/>
      <group priority="1">
        <role name="taker" task="attacker" relative="ball" x="-0.25" y="0"/>
      </group>
      <group priority="2">
        <role name="short" task="attacker" relative="ball-x" x="1" y="0"/>
        <role name="back" task="midfielder" relative="ball-x" x="-3" y="0"/>
      </group>
      <group priority="3">
        <role name="far_post" task="attacker" relative="ball-x" x="4" y="3" max-x="12"/>
        <role name="midfield" task="midfielder" relative="ball-x" x="-2" y="-4"/>
        <role name="stopper" task="defender" x="-8" y="0"/>
        <role name="back_left" task="defender" x="-10" y="3"/>
        <role name="back_right" task="defender" x="-10" y="-3"/>
        <role name="wing" task="midfielder" relative="ball-x" x="0" y="-6"/>
        <role name="sweeper" task="defender" x="-12" y="0"/>
      </group>
    </match>
    <switch to="succeed" when="play_on"/>
  </state>
</play>
