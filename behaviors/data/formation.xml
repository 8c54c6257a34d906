<?xml version="1.0" encoding="UTF-8"?>
<!-- The default 11-player formation: 1 goalie, 4 defenders, 3 midfielders, 3 forwards. -->
<formation ball_attraction_x="0.5" ball_attraction_y="0.4" set_play_distance_m="2.2"
           shoot_distance_m="9" pass_distance_m="8" goalie_kick_distance_m="2.5">
  <player unum="1" role="goalie" x="-14.2" y="0" kickoff_x="-14.2" kickoff_y="0"/>
  <player unum="2" role="defender" x="-10" y="-5" kickoff_x="-10" kickoff_y="-5"/>
  <player unum="3" role="defender" x="-11" y="-1.5" kickoff_x="-11" kickoff_y="-1.5"/>
  <player unum="4" role="defender" x="-11" y="1.5" kickoff_x="-11" kickoff_y="1.5"/>
  <player unum="5" role="defender" x="-10" y="5" kickoff_x="-10" kickoff_y="5"/>
  <player unum="6" role="midfielder" x="-5" y="-4" kickoff_x="-6" kickoff_y="-4"/>
  <player unum="7" role="midfielder" x="-5" y="0" kickoff_x="-5" kickoff_y="0"/>
  <player unum="8" role="midfielder" x="-5" y="4" kickoff_x="-6" kickoff_y="4"/>
  <!-- The centre forward takes the kick-offs: in start.sh's mix unum 9 is type 2, which turns
       and lines up behind the ball in about half the time of type 3 (unum 10). -->
  <player unum="9" role="forward" x="-0.3" y="0" kickoff_x="-0.3" kickoff_y="0"/>
  <player unum="10" role="forward" x="0" y="-5" kickoff_x="-2" kickoff_y="-5"/>
  <player unum="11" role="forward" x="0" y="5" kickoff_x="-2" kickoff_y="5"/>
</formation>
