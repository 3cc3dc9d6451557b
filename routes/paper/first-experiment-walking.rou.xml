<?xml version="1.0" encoding="UTF-8"?>
<!-- The paper's first experiment walking: the three users of first-experiment.users.csv (premium at
     x = 0 and 40 m, regular at 250 m, on the row at y = 0 of networks/paper-rect) depart at t = 0 from
     where they stand and walk east at SUMO's default pedestrian speed (vClass pedestrian's 1.39 m/s
     times each person's speed factor, drawn with [sumo] seed): about 200 m in the 150 s run.
     The vTypes' qos.class params give the classes (docs/crowds.md). -->
<routes>
    <vType id="premium" vClass="pedestrian" color="1,0.8,0">
        <param key="qos.class" value="premium"/>
    </vType>
    <vType id="regular" vClass="pedestrian" color="0,0.6,1">
        <param key="qos.class" value="regular"/>
    </vType>

    <person id="P1" type="premium" depart="0" departPos="0.00"><walk edges="r08" arrivalPos="-1"/></person>
    <person id="P2" type="premium" depart="0" departPos="40.00"><walk edges="r08" arrivalPos="-1"/></person>
    <person id="R" type="regular" depart="0" departPos="250.00"><walk edges="r08" arrivalPos="-1"/></person>
</routes>
