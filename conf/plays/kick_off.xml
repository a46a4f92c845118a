<?xml version="1.0"?>
<!-- Set play: our kick-off. The kicker is chosen once (the robot nearest the spot behind the ball keeps
     the job), the rest wait in the own half; once the ball is in play the play is done. -->
<play name="kick_off" attribute="attack" applicable="our_kick_off" abort="not (our_kick_off or play_on)"
      score="10" timeout="15">
  <state name="take">
    <match mode="once">
      <goalie task="keeper" x="-14" y="0"/>
      <group priority="1">
        <role name="kicker" task="attacker" relative="ball" x="-0.25" y="0"/>
      </group>
      <group priority="2">
        <role name="receiver_left" task="attacker" x="-1.5" y="3" max-x="-0.5"/>
        <role name="receiver_right" task="attacker" x="-1.5" y="-3" max-x="-0.5"/>
      </group>
      <group priority="3">
        <role name="wing_left" task="midfielder" x="-3" y="6"/>
        <role name="wing_right" task="midfielder" x="-3" y="-6"/>
        <role name="midfield" task="midfielder" x="-4" y="0"/>
        <role name="stopper" task="defender" x="-8" y="0"/>
        <role name="back_left" task="defender" x="-10" y="3"/>
        <role name="back_right" task="defender" x="-10" y="-3"/>
        <role name="sweeper" task="defender" x="-12" y="0"/>
      </group>
    </match>
    <switch to="follow" when="play_on"/>
  </state>
  <!-- The first seconds of play: keep the same robots (no new match), then hand over to open play. -->
  <state name="follow">
    <match mode="none">
      <goalie task="keeper" x="-14" y="0"/>
      <group priority="1">
        <role name="kicker" task="attacker" relative="ball" x="-0.2" y="0"/>
      </group>
      <group priority="2">
        <role name="receiver_left" task="attacker" relative="ball" x="-1.5" y="2.5"/>
        <role name="receiver_right" task="attacker" relative="ball" x="-1.5" y="-2.5"/>
      </group>
      <group priority="3">
        <role name="wing_left" task="midfielder" x="-2" y="6"/>
        <role name="wing_right" task="midfielder" x="-2" y="-6"/>
        <role name="midfield" task="midfielder" x="-4" y="0"/>
        <role name="stopper" task="defender" x="-8" y="0"/>
        <role name="back_left" task="defender" x="-10" y="3"/>
        <role name="back_right" task="defender" x="-10" y="-3"/>
        <role name="sweeper" task="defender" x="-12" y="0"/>
      </group>
    </match>
    <switch to="succeed" when="play_on" after="3"/>
  </state>
</play>
