<?xml version="1.0" encoding="UTF-8"?>
<!-- fast-turn (routes/anticipation/fast-turn.toml): the turn crowd of routes/turn/turn.rou.xml, 600
     persons (180 premium in front over 0-45 s, 420 regular behind over 45-165 s), walking at a desired
     1.5-2 m/s (maxSpeed 2 times a speedFactor drawn from normc(0.875,0.0625,0.75,1.0)) from
     (700,0), 300 m before the corner (departPos 200 on e1), round the corner (1000,0) and north.
     Written by scripts/make-anticipation-crowds.py: edit the script, not this file. -->
<routes>
    <vType id="premium" vClass="pedestrian" maxSpeed="2" speedFactor="normc(0.875,0.0625,0.75,1.0)" color="1,0.8,0">
        <param key="qos.class" value="premium"/>
    </vType>
    <vType id="regular" vClass="pedestrian" maxSpeed="2" speedFactor="normc(0.875,0.0625,0.75,1.0)" color="0,0.6,1">
        <param key="qos.class" value="regular"/>
    </vType>

    <personFlow id="premium" type="premium" begin="0" end="45" number="180" departPos="200">
        <walk edges="e1 n0 n1" arrivalPos="-1"/>
    </personFlow>
    <personFlow id="regular" type="regular" begin="45" end="165" number="420" departPos="200">
        <walk edges="e1 n0 n1" arrivalPos="-1"/>
    </personFlow>
</routes>
