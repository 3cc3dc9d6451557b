<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by scripts/make-city-crowd.py: 20000 walkers, 6000 premium, departing within 5 s at random positions along the first 1000 m of networks/avenue. -->
<routes>
    <vType id="premium" vClass="pedestrian" maxSpeed="1.3" speedFactor="1.0" speedDev="0.1" color="1,0.8,0">
        <param key="qos.class" value="premium"/>
    </vType>
    <vType id="regular" vClass="pedestrian" maxSpeed="1.3" speedFactor="1.0" speedDev="0.1" color="0,0.6,1">
        <param key="qos.class" value="regular"/>
    </vType>
    <personFlow id="premium-av0" type="premium" begin="0" end="5" number="3000" departPos="random">
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </personFlow>
    <personFlow id="premium-av1" type="premium" begin="0" end="5" number="3000" departPos="random">
        <walk edges="av1 av2 av3" arrivalPos="-1"/>
    </personFlow>
    <personFlow id="regular-av0" type="regular" begin="0" end="5" number="7000" departPos="random">
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </personFlow>
    <personFlow id="regular-av1" type="regular" begin="0" end="5" number="7000" departPos="random">
        <walk edges="av1 av2 av3" arrivalPos="-1"/>
    </personFlow>
</routes>
