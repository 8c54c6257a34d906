<?xml version="1.0" encoding="UTF-8"?>
<!-- A 3-player formation for short CI games: a goalie and two field players near the centre. -->
<formation ball_attraction_x="0.6" ball_attraction_y="0.5" set_play_distance_m="2.2"
           shoot_distance_m="9" pass_distance_m="8" goalie_kick_distance_m="2.5">
  <player unum="1" role="goalie" x="-14.2" y="0" kickoff_x="-14.2" kickoff_y="0"/>
  <player unum="2" role="forward" x="-0.5" y="0" kickoff_x="-0.4" kickoff_y="0"/>
  <player unum="3" role="midfielder" x="-4" y="2" kickoff_x="-4" kickoff_y="2"/>
</formation>
