<?xml version="1.0" encoding="UTF-8"?>
<!-- Example mapping of player classes to tree files and root behaviors (docs/behavior.md, "Player classes").
     The same <player-classes> element can sit inside conf/agent.xml; tree paths are relative to this file. -->
<player-classes default="field">
  <class name="keeper" tree="toy_patrol.xml" root="guard" numbers="1"/>
  <class name="field" tree="toy_patrol.xml" root="patrol" numbers="2-11"/>
</player-classes>
