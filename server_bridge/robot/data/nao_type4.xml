<?xml version="1.0" encoding="UTF-8"?>
<!-- NAO hetero type 4 (toes), rcssserver3d 0.7.3 nao_hetero.rsg. Centres and anchors are
     relative to the torso centre at spawn, in the robot frame (+x right, +y forward, +z up);
     every body is axis-aligned at spawn and every joint angle reads 0 there. -->
<robot name="nao_type4" type="4" spawn_torso_z="1.5">
  <body name="torso" mass="1.2171" shape="box" sx="0.1" sy="0.1" sz="0.18" x="0.0" y="0.0" z="0.0" collider="robot"/>
  <body name="neck" parent="torso" mass="0.05" shape="capsule" radius="0.015" length="0.08" x="0.0" y="0.0" z="0.09" collider="robot"/>
  <body name="head" parent="neck" mass="0.35" shape="sphere" radius="0.065" x="0.0" y="0.0" z="0.155" collider="robot"/>
  <body name="rshoulder" parent="torso" mass="0.07" shape="sphere" radius="0.01" x="0.098" y="0.0" z="0.075" collider="none"/>
  <body name="rupperarm" parent="rshoulder" mass="0.15" shape="box" sx="0.07" sy="0.08" sz="0.06" x="0.108" y="0.02" z="0.075" collider="robot" freeze_effectors="rae1 rae2 rae3 rae4"/>
  <body name="relbow" parent="rupperarm" mass="0.035" shape="sphere" radius="0.01" x="0.098" y="0.09" z="0.084" collider="none"/>
  <body name="rlowerarm" parent="relbow" mass="0.2" shape="box" sx="0.05" sy="0.11" sz="0.05" x="0.098" y="0.14" z="0.084" collider="robot" freeze_effectors="rae1 rae2 rae3 rae4"/>
  <body name="rhip1" parent="torso" mass="0.09" shape="sphere" radius="0.01" x="0.055" y="-0.01" z="-0.115" collider="none"/>
  <body name="rhip2" parent="rhip1" mass="0.125" shape="sphere" radius="0.01" x="0.055" y="-0.01" z="-0.115" collider="none"/>
  <body name="rthigh" parent="rhip2" mass="0.275" shape="box" sx="0.07" sy="0.07" sz="0.14" x="0.055" y="0.0" z="-0.155" collider="robot" not_collide_with="torso" freeze_effectors="rle1 rle2 rle3 rle4 rle5 rle6 rle7"/>
  <body name="rshank" parent="rthigh" mass="0.225" shape="box" sx="0.08" sy="0.07" sz="0.11" x="0.055" y="0.005" z="-0.28" collider="robot" not_collide_with="rthigh" freeze_effectors="rle1 rle2 rle3 rle4 rle5 rle6 rle7"/>
  <body name="rankle" parent="rshank" mass="0.125" shape="sphere" radius="0.01" x="0.055" y="-0.005" z="-0.335" collider="none"/>
  <body name="rfoot" parent="rankle" mass="0.177801465" shape="box" sx="0.08" sy="0.124482344" sz="0.02" x="0.055" y="0.007241172" z="-0.375" collider="foot" not_collide_with="rshank" freeze_effectors="rle1 rle2 rle3 rle4 rle5 rle6 rle7"/>
  <body name="rtoe" parent="rfoot" mass="0.022198535" shape="box" sx="0.08" sy="0.035517656" sz="0.01" x="0.055" y="0.087241172" z="-0.38" collider="foot" not_collide_with="rfoot" freeze_effectors="rle1 rle2 rle3 rle4 rle5 rle6 rle7"/>
  <body name="lshoulder" parent="torso" mass="0.07" shape="sphere" radius="0.01" x="-0.098" y="0.0" z="0.075" collider="none"/>
  <body name="lupperarm" parent="lshoulder" mass="0.15" shape="box" sx="0.07" sy="0.08" sz="0.06" x="-0.108" y="0.02" z="0.075" collider="robot" freeze_effectors="lae1 lae2 lae3 lae4"/>
  <body name="lelbow" parent="lupperarm" mass="0.035" shape="sphere" radius="0.01" x="-0.098" y="0.09" z="0.084" collider="none"/>
  <body name="llowerarm" parent="lelbow" mass="0.2" shape="box" sx="0.05" sy="0.11" sz="0.05" x="-0.098" y="0.14" z="0.084" collider="robot" freeze_effectors="lae1 lae2 lae3 lae4"/>
  <body name="lhip1" parent="torso" mass="0.09" shape="sphere" radius="0.01" x="-0.055" y="-0.01" z="-0.115" collider="none"/>
  <body name="lhip2" parent="lhip1" mass="0.125" shape="sphere" radius="0.01" x="-0.055" y="-0.01" z="-0.115" collider="none"/>
  <body name="lthigh" parent="lhip2" mass="0.275" shape="box" sx="0.07" sy="0.07" sz="0.14" x="-0.055" y="0.0" z="-0.155" collider="robot" not_collide_with="torso" freeze_effectors="lle1 lle2 lle3 lle4 lle5 lle6 lle7"/>
  <body name="lshank" parent="lthigh" mass="0.225" shape="box" sx="0.08" sy="0.07" sz="0.11" x="-0.055" y="0.005" z="-0.28" collider="robot" not_collide_with="lthigh" freeze_effectors="lle1 lle2 lle3 lle4 lle5 lle6 lle7"/>
  <body name="lankle" parent="lshank" mass="0.125" shape="sphere" radius="0.01" x="-0.055" y="-0.005" z="-0.335" collider="none"/>
  <body name="lfoot" parent="lankle" mass="0.177801465" shape="box" sx="0.08" sy="0.124482344" sz="0.02" x="-0.055" y="0.007241172" z="-0.375" collider="foot" not_collide_with="lshank" freeze_effectors="lle1 lle2 lle3 lle4 lle5 lle6 lle7"/>
  <body name="ltoe" parent="lfoot" mass="0.022198535" shape="box" sx="0.08" sy="0.035517656" sz="0.01" x="-0.055" y="0.087241172" z="-0.38" collider="foot" not_collide_with="lfoot" freeze_effectors="lle1 lle2 lle3 lle4 lle5 lle6 lle7"/>
  <joint perceptor="hj1" effector="he1" parent="torso" child="neck" x="0.0" y="0.0" z="0.09" ax="0.0" ay="0.0" az="1.0" min_deg="-120.0" max_deg="120.0" max_speed_rad_s="6.13954"/>
  <joint perceptor="hj2" effector="he2" parent="neck" child="head" x="0.0" y="0.0" z="0.15" ax="1.0" ay="0.0" az="0.0" min_deg="-45.0" max_deg="45.0" max_speed_rad_s="6.13954"/>
  <joint perceptor="raj1" effector="rae1" parent="torso" child="rshoulder" x="0.098" y="0.0" z="0.075" ax="1.0" ay="0.0" az="0.0" min_deg="-120.0" max_deg="120.0" max_speed_rad_s="6.13954"/>
  <joint perceptor="raj2" effector="rae2" parent="rshoulder" child="rupperarm" x="0.098" y="0.0" z="0.075" ax="0.0" ay="0.0" az="1.0" min_deg="-95.0" max_deg="1.0" max_speed_rad_s="6.13954"/>
  <joint perceptor="raj3" effector="rae3" parent="rupperarm" child="relbow" x="0.098" y="0.09" z="0.084" ax="0.0" ay="1.0" az="0.0" min_deg="-120.0" max_deg="120.0" max_speed_rad_s="6.13954"/>
  <joint perceptor="raj4" effector="rae4" parent="relbow" child="rlowerarm" x="0.098" y="0.09" z="0.084" ax="0.0" ay="0.0" az="1.0" min_deg="-1.0" max_deg="90.0" max_speed_rad_s="6.13954"/>
  <joint perceptor="rlj1" effector="rle1" parent="torso" child="rhip1" x="0.055" y="-0.01" z="-0.115" ax="-0.7071" ay="0.0" az="0.7071" min_deg="-90.0" max_deg="1.0" max_speed_rad_s="6.13954"/>
  <joint perceptor="rlj2" effector="rle2" parent="rhip1" child="rhip2" x="0.055" y="-0.01" z="-0.115" ax="0.0" ay="1.0" az="0.0" min_deg="-45.0" max_deg="25.0" max_speed_rad_s="6.13954"/>
  <joint perceptor="rlj3" effector="rle3" parent="rhip2" child="rthigh" x="0.055" y="-0.01" z="-0.115" ax="1.0" ay="0.0" az="0.0" min_deg="-25.0" max_deg="100.0" max_speed_rad_s="6.13954"/>
  <joint perceptor="rlj4" effector="rle4" parent="rthigh" child="rshank" x="0.055" y="-0.005" z="-0.235" ax="1.0" ay="0.0" az="0.0" min_deg="-130.0" max_deg="1.0" max_speed_rad_s="6.13954"/>
  <joint perceptor="rlj5" effector="rle5" parent="rshank" child="rankle" x="0.055" y="-0.005" z="-0.335" ax="1.0" ay="0.0" az="0.0" min_deg="-45.0" max_deg="75.0" max_speed_rad_s="6.13954"/>
  <joint perceptor="rlj6" effector="rle6" parent="rankle" child="rfoot" x="0.055" y="-0.022758828" z="-0.34" ax="0.0" ay="1.0" az="0.0" min_deg="-25.0" max_deg="45.0" max_speed_rad_s="6.13954"/>
  <joint perceptor="rlj7" effector="rle7" parent="rfoot" child="rtoe" x="0.055" y="0.069482344" z="-0.385" ax="1.0" ay="0.0" az="0.0" min_deg="-1.0" max_deg="70.0" max_speed_rad_s="6.13954"/>
  <joint perceptor="laj1" effector="lae1" parent="torso" child="lshoulder" x="-0.098" y="0.0" z="0.075" ax="1.0" ay="0.0" az="0.0" min_deg="-120.0" max_deg="120.0" max_speed_rad_s="6.13954"/>
  <joint perceptor="laj2" effector="lae2" parent="lshoulder" child="lupperarm" x="-0.098" y="0.0" z="0.075" ax="0.0" ay="0.0" az="1.0" min_deg="-1.0" max_deg="95.0" max_speed_rad_s="6.13954"/>
  <joint perceptor="laj3" effector="lae3" parent="lupperarm" child="lelbow" x="-0.098" y="0.09" z="0.084" ax="0.0" ay="1.0" az="0.0" min_deg="-120.0" max_deg="120.0" max_speed_rad_s="6.13954"/>
  <joint perceptor="laj4" effector="lae4" parent="lelbow" child="llowerarm" x="-0.098" y="0.09" z="0.084" ax="0.0" ay="0.0" az="1.0" min_deg="-90.0" max_deg="1.0" max_speed_rad_s="6.13954"/>
  <joint perceptor="llj1" effector="lle1" parent="torso" child="lhip1" x="-0.055" y="-0.01" z="-0.115" ax="-0.7071" ay="0.0" az="-0.7071" min_deg="-90.0" max_deg="1.0" max_speed_rad_s="6.13954"/>
  <joint perceptor="llj2" effector="lle2" parent="lhip1" child="lhip2" x="-0.055" y="-0.01" z="-0.115" ax="0.0" ay="1.0" az="0.0" min_deg="-25.0" max_deg="45.0" max_speed_rad_s="6.13954"/>
  <joint perceptor="llj3" effector="lle3" parent="lhip2" child="lthigh" x="-0.055" y="-0.01" z="-0.115" ax="1.0" ay="0.0" az="0.0" min_deg="-25.0" max_deg="100.0" max_speed_rad_s="6.13954"/>
  <joint perceptor="llj4" effector="lle4" parent="lthigh" child="lshank" x="-0.055" y="-0.005" z="-0.235" ax="1.0" ay="0.0" az="0.0" min_deg="-130.0" max_deg="1.0" max_speed_rad_s="6.13954"/>
  <joint perceptor="llj5" effector="lle5" parent="lshank" child="lankle" x="-0.055" y="-0.005" z="-0.335" ax="1.0" ay="0.0" az="0.0" min_deg="-45.0" max_deg="75.0" max_speed_rad_s="6.13954"/>
  <joint perceptor="llj6" effector="lle6" parent="lankle" child="lfoot" x="-0.055" y="-0.022758828" z="-0.34" ax="0.0" ay="1.0" az="0.0" min_deg="-45.0" max_deg="25.0" max_speed_rad_s="6.13954"/>
  <joint perceptor="llj7" effector="lle7" parent="lfoot" child="ltoe" x="-0.055" y="0.069482344" z="-0.385" ax="1.0" ay="0.0" az="0.0" min_deg="-1.0" max_deg="70.0" max_speed_rad_s="6.13954"/>
  <camera body="head"/>
  <touch name="rf" body="rfoot"/>
  <touch name="lf" body="lfoot"/>
  <touch name="rf1" body="rtoe"/>
  <touch name="lf1" body="ltoe"/>
</robot>
