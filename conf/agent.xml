<?xml version="1.0"?>
<!-- Roost agent configuration: schema in docs/config.md. Positions are in the team's own frame
     (own goal at -x), in metres and degrees, used for the beam before kick-off and after goals. -->
<agent>
  <controller gain="8"/>
  <!-- Motion's automatic get-up from the back plays getup_back_type4 on every body (types 0, 2, 4):
       roost-server's referee freezes a robot's limbs for 1 s when they overlap >= 4 cm (the self-collision
       foul, in play modes only), and getup_back's arm push puts the lower arms into the shanks every time,
       so in session 4's matches no robot ever got up from its back (docs/soccer.md, session 5). -->
  <get-up back="getup_back_type4"/>
  <!-- Robot types: with the referee's self-collision foul types 0, 2 and 4 get up from the back with
       getup_back_type4 (SoccerTest.GetsUpFromTheBackWhilePlayRuns, 2 of 2 runs each); types 1 and 3 did
       not (0 of 2 each, self-collision fouls), so we field none of them. The league's rules (at least three
       types, at most seven of one, at most nine of two together) leave two players of a third type: the
       two outer defenders (type 4), who are the least often at the ball. -->
  <players>
    <player unum="1"  type="0" class="keeper"     x="-14.0" y="0.0"/>
    <player unum="2"  type="4" class="defender"   x="-10.0" y="-4.0"/>
    <player unum="3"  type="4" class="defender"   x="-10.0" y="4.0"/>
    <player unum="4"  type="2" class="defender"   x="-11.0" y="0.0"/>
    <player unum="5"  type="0" class="midfielder" x="-6.0"  y="-6.0"/>
    <player unum="6"  type="0" class="midfielder" x="-6.0"  y="0.0"/>
    <player unum="7"  type="2" class="midfielder" x="-6.0"  y="6.0"/>
    <player unum="8"  type="0" class="attacker"   x="-2.5"  y="-7.0"/>
    <player unum="9"  type="0" class="attacker"   x="-0.7"  y="0.0"/>
    <player unum="10" type="0" class="attacker"   x="-2.5"  y="7.0"/>
    <player unum="11" type="0" class="attacker"   x="-3.0"  y="-2.5"/>
  </players>
  <!-- Which behavior tree each player class plays (docs/behavior.md); paths relative to this file. -->
  <player-classes default="field">
    <class name="keeper" tree="behaviors/keeper.xml"/>
    <class name="defender" tree="behaviors/defender.xml"/>
    <class name="midfielder" tree="behaviors/midfielder.xml"/>
    <class name="attacker" tree="behaviors/attacker.xml"/>
    <class name="field" tree="behaviors/player.xml"/>
  </player-classes>
</agent>
