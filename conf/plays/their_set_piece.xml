<?xml version="1.0"?>
<!-- The opponent's kick-off, kick-in, corner, goal kick or free kick: keep the rules' distance, close the
     way to the own goal. -->
<play name="their_set_piece" attribute="defense" applicable="theirs_set_piece" score="10" timeout="30">
  <state name="wall">
    <match mode="always">
      <goalie task="keeper" x="-14" y="0"/>
      <group priority="1">
        <role name="wall" task="defender" relative="ball" x="-2.2" y="0" min-x="-13"/>
      </group>
      <group priority="2">
        <role name="block_left" task="defender" relative="ball" x="-3" y="1.5" min-x="-13"/>
        <role name="block_right" task="defender" relative="ball" x="-3" y="-1.5" min-x="-13"/>
      </group>
      <group priority="3">
        <role name="stopper" task="defender" x="-11" y="0"/>
        <role name="back_left" task="defender" x="-11" y="3"/>
        <role name="back_right" task="defender" x="-11" y="-3"/>
        <role name="mark_left" task="midfielder" relative="ball-x" x="-4" y="5" min-x="-12" max-x="-1"/>
        <role name="mark_right" task="midfielder" relative="ball-x" x="-4" y="-5" min-x="-12" max-x="-1"/>
        <role name="outlet_left" task="attacker" x="-2" y="4"/>
        <role name="outlet_right" task="attacker" x="-2" y="-4"/>
      </group>
    </match>
    <switch to="succeed" when="play_on"/>
  </state>
</play>
