<?xml version="1.0" encoding="UTF-8"?>
<!-- stop-go (routes/anticipation/stop-go.toml): the parade's 600 persons (180 premium in front over
     0-45 s, 420 regular behind over 45-165 s) walking east on networks/avenue from (0,0) at
     1.3 m/s (speedDev 0), each stopping where it arrives at about t = 200 s (its stop's endPos: 1.16 m/s
     times the time it has walked by then) and walking on 60 s later (the stop's duration): the crowd halts
     and starts again together. Written by scripts/make-anticipation-crowds.py: edit the script, not this file. -->
<routes>
    <vType id="premium" vClass="pedestrian" maxSpeed="1.3" speedFactor="1.0" speedDev="0" color="1,0.8,0">
        <param key="qos.class" value="premium"/>
    </vType>
    <vType id="regular" vClass="pedestrian" maxSpeed="1.3" speedFactor="1.0" speedDev="0" color="0,0.6,1">
        <param key="qos.class" value="regular"/>
    </vType>

    <person id="premium.0" type="premium" depart="0.00" departPos="0">
        <walk edges="av0" arrivalPos="232.00"/>
        <stop lane="av0_0" endPos="232.00" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.1" type="premium" depart="0.25" departPos="0">
        <walk edges="av0" arrivalPos="231.71"/>
        <stop lane="av0_0" endPos="231.71" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.2" type="premium" depart="0.50" departPos="0">
        <walk edges="av0" arrivalPos="231.42"/>
        <stop lane="av0_0" endPos="231.42" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.3" type="premium" depart="0.75" departPos="0">
        <walk edges="av0" arrivalPos="231.13"/>
        <stop lane="av0_0" endPos="231.13" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.4" type="premium" depart="1.00" departPos="0">
        <walk edges="av0" arrivalPos="230.84"/>
        <stop lane="av0_0" endPos="230.84" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.5" type="premium" depart="1.25" departPos="0">
        <walk edges="av0" arrivalPos="230.55"/>
        <stop lane="av0_0" endPos="230.55" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.6" type="premium" depart="1.50" departPos="0">
        <walk edges="av0" arrivalPos="230.26"/>
        <stop lane="av0_0" endPos="230.26" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.7" type="premium" depart="1.75" departPos="0">
        <walk edges="av0" arrivalPos="229.97"/>
        <stop lane="av0_0" endPos="229.97" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.8" type="premium" depart="2.00" departPos="0">
        <walk edges="av0" arrivalPos="229.68"/>
        <stop lane="av0_0" endPos="229.68" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.9" type="premium" depart="2.25" departPos="0">
        <walk edges="av0" arrivalPos="229.39"/>
        <stop lane="av0_0" endPos="229.39" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.10" type="premium" depart="2.50" departPos="0">
        <walk edges="av0" arrivalPos="229.10"/>
        <stop lane="av0_0" endPos="229.10" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.11" type="premium" depart="2.75" departPos="0">
        <walk edges="av0" arrivalPos="228.81"/>
        <stop lane="av0_0" endPos="228.81" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.12" type="premium" depart="3.00" departPos="0">
        <walk edges="av0" arrivalPos="228.52"/>
        <stop lane="av0_0" endPos="228.52" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.13" type="premium" depart="3.25" departPos="0">
        <walk edges="av0" arrivalPos="228.23"/>
        <stop lane="av0_0" endPos="228.23" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.14" type="premium" depart="3.50" departPos="0">
        <walk edges="av0" arrivalPos="227.94"/>
        <stop lane="av0_0" endPos="227.94" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.15" type="premium" depart="3.75" departPos="0">
        <walk edges="av0" arrivalPos="227.65"/>
        <stop lane="av0_0" endPos="227.65" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.16" type="premium" depart="4.00" departPos="0">
        <walk edges="av0" arrivalPos="227.36"/>
        <stop lane="av0_0" endPos="227.36" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.17" type="premium" depart="4.25" departPos="0">
        <walk edges="av0" arrivalPos="227.07"/>
        <stop lane="av0_0" endPos="227.07" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.18" type="premium" depart="4.50" departPos="0">
        <walk edges="av0" arrivalPos="226.78"/>
        <stop lane="av0_0" endPos="226.78" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.19" type="premium" depart="4.75" departPos="0">
        <walk edges="av0" arrivalPos="226.49"/>
        <stop lane="av0_0" endPos="226.49" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.20" type="premium" depart="5.00" departPos="0">
        <walk edges="av0" arrivalPos="226.20"/>
        <stop lane="av0_0" endPos="226.20" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.21" type="premium" depart="5.25" departPos="0">
        <walk edges="av0" arrivalPos="225.91"/>
        <stop lane="av0_0" endPos="225.91" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.22" type="premium" depart="5.50" departPos="0">
        <walk edges="av0" arrivalPos="225.62"/>
        <stop lane="av0_0" endPos="225.62" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.23" type="premium" depart="5.75" departPos="0">
        <walk edges="av0" arrivalPos="225.33"/>
        <stop lane="av0_0" endPos="225.33" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.24" type="premium" depart="6.00" departPos="0">
        <walk edges="av0" arrivalPos="225.04"/>
        <stop lane="av0_0" endPos="225.04" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.25" type="premium" depart="6.25" departPos="0">
        <walk edges="av0" arrivalPos="224.75"/>
        <stop lane="av0_0" endPos="224.75" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.26" type="premium" depart="6.50" departPos="0">
        <walk edges="av0" arrivalPos="224.46"/>
        <stop lane="av0_0" endPos="224.46" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.27" type="premium" depart="6.75" departPos="0">
        <walk edges="av0" arrivalPos="224.17"/>
        <stop lane="av0_0" endPos="224.17" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.28" type="premium" depart="7.00" departPos="0">
        <walk edges="av0" arrivalPos="223.88"/>
        <stop lane="av0_0" endPos="223.88" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.29" type="premium" depart="7.25" departPos="0">
        <walk edges="av0" arrivalPos="223.59"/>
        <stop lane="av0_0" endPos="223.59" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.30" type="premium" depart="7.50" departPos="0">
        <walk edges="av0" arrivalPos="223.30"/>
        <stop lane="av0_0" endPos="223.30" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.31" type="premium" depart="7.75" departPos="0">
        <walk edges="av0" arrivalPos="223.01"/>
        <stop lane="av0_0" endPos="223.01" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.32" type="premium" depart="8.00" departPos="0">
        <walk edges="av0" arrivalPos="222.72"/>
        <stop lane="av0_0" endPos="222.72" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.33" type="premium" depart="8.25" departPos="0">
        <walk edges="av0" arrivalPos="222.43"/>
        <stop lane="av0_0" endPos="222.43" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.34" type="premium" depart="8.50" departPos="0">
        <walk edges="av0" arrivalPos="222.14"/>
        <stop lane="av0_0" endPos="222.14" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.35" type="premium" depart="8.75" departPos="0">
        <walk edges="av0" arrivalPos="221.85"/>
        <stop lane="av0_0" endPos="221.85" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.36" type="premium" depart="9.00" departPos="0">
        <walk edges="av0" arrivalPos="221.56"/>
        <stop lane="av0_0" endPos="221.56" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.37" type="premium" depart="9.25" departPos="0">
        <walk edges="av0" arrivalPos="221.27"/>
        <stop lane="av0_0" endPos="221.27" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.38" type="premium" depart="9.50" departPos="0">
        <walk edges="av0" arrivalPos="220.98"/>
        <stop lane="av0_0" endPos="220.98" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.39" type="premium" depart="9.75" departPos="0">
        <walk edges="av0" arrivalPos="220.69"/>
        <stop lane="av0_0" endPos="220.69" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.40" type="premium" depart="10.00" departPos="0">
        <walk edges="av0" arrivalPos="220.40"/>
        <stop lane="av0_0" endPos="220.40" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.41" type="premium" depart="10.25" departPos="0">
        <walk edges="av0" arrivalPos="220.11"/>
        <stop lane="av0_0" endPos="220.11" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.42" type="premium" depart="10.50" departPos="0">
        <walk edges="av0" arrivalPos="219.82"/>
        <stop lane="av0_0" endPos="219.82" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.43" type="premium" depart="10.75" departPos="0">
        <walk edges="av0" arrivalPos="219.53"/>
        <stop lane="av0_0" endPos="219.53" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.44" type="premium" depart="11.00" departPos="0">
        <walk edges="av0" arrivalPos="219.24"/>
        <stop lane="av0_0" endPos="219.24" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.45" type="premium" depart="11.25" departPos="0">
        <walk edges="av0" arrivalPos="218.95"/>
        <stop lane="av0_0" endPos="218.95" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.46" type="premium" depart="11.50" departPos="0">
        <walk edges="av0" arrivalPos="218.66"/>
        <stop lane="av0_0" endPos="218.66" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.47" type="premium" depart="11.75" departPos="0">
        <walk edges="av0" arrivalPos="218.37"/>
        <stop lane="av0_0" endPos="218.37" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.48" type="premium" depart="12.00" departPos="0">
        <walk edges="av0" arrivalPos="218.08"/>
        <stop lane="av0_0" endPos="218.08" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.49" type="premium" depart="12.25" departPos="0">
        <walk edges="av0" arrivalPos="217.79"/>
        <stop lane="av0_0" endPos="217.79" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.50" type="premium" depart="12.50" departPos="0">
        <walk edges="av0" arrivalPos="217.50"/>
        <stop lane="av0_0" endPos="217.50" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.51" type="premium" depart="12.75" departPos="0">
        <walk edges="av0" arrivalPos="217.21"/>
        <stop lane="av0_0" endPos="217.21" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.52" type="premium" depart="13.00" departPos="0">
        <walk edges="av0" arrivalPos="216.92"/>
        <stop lane="av0_0" endPos="216.92" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.53" type="premium" depart="13.25" departPos="0">
        <walk edges="av0" arrivalPos="216.63"/>
        <stop lane="av0_0" endPos="216.63" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.54" type="premium" depart="13.50" departPos="0">
        <walk edges="av0" arrivalPos="216.34"/>
        <stop lane="av0_0" endPos="216.34" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.55" type="premium" depart="13.75" departPos="0">
        <walk edges="av0" arrivalPos="216.05"/>
        <stop lane="av0_0" endPos="216.05" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.56" type="premium" depart="14.00" departPos="0">
        <walk edges="av0" arrivalPos="215.76"/>
        <stop lane="av0_0" endPos="215.76" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.57" type="premium" depart="14.25" departPos="0">
        <walk edges="av0" arrivalPos="215.47"/>
        <stop lane="av0_0" endPos="215.47" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.58" type="premium" depart="14.50" departPos="0">
        <walk edges="av0" arrivalPos="215.18"/>
        <stop lane="av0_0" endPos="215.18" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.59" type="premium" depart="14.75" departPos="0">
        <walk edges="av0" arrivalPos="214.89"/>
        <stop lane="av0_0" endPos="214.89" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.60" type="premium" depart="15.00" departPos="0">
        <walk edges="av0" arrivalPos="214.60"/>
        <stop lane="av0_0" endPos="214.60" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.61" type="premium" depart="15.25" departPos="0">
        <walk edges="av0" arrivalPos="214.31"/>
        <stop lane="av0_0" endPos="214.31" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.62" type="premium" depart="15.50" departPos="0">
        <walk edges="av0" arrivalPos="214.02"/>
        <stop lane="av0_0" endPos="214.02" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.63" type="premium" depart="15.75" departPos="0">
        <walk edges="av0" arrivalPos="213.73"/>
        <stop lane="av0_0" endPos="213.73" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.64" type="premium" depart="16.00" departPos="0">
        <walk edges="av0" arrivalPos="213.44"/>
        <stop lane="av0_0" endPos="213.44" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.65" type="premium" depart="16.25" departPos="0">
        <walk edges="av0" arrivalPos="213.15"/>
        <stop lane="av0_0" endPos="213.15" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.66" type="premium" depart="16.50" departPos="0">
        <walk edges="av0" arrivalPos="212.86"/>
        <stop lane="av0_0" endPos="212.86" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.67" type="premium" depart="16.75" departPos="0">
        <walk edges="av0" arrivalPos="212.57"/>
        <stop lane="av0_0" endPos="212.57" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.68" type="premium" depart="17.00" departPos="0">
        <walk edges="av0" arrivalPos="212.28"/>
        <stop lane="av0_0" endPos="212.28" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.69" type="premium" depart="17.25" departPos="0">
        <walk edges="av0" arrivalPos="211.99"/>
        <stop lane="av0_0" endPos="211.99" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.70" type="premium" depart="17.50" departPos="0">
        <walk edges="av0" arrivalPos="211.70"/>
        <stop lane="av0_0" endPos="211.70" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.71" type="premium" depart="17.75" departPos="0">
        <walk edges="av0" arrivalPos="211.41"/>
        <stop lane="av0_0" endPos="211.41" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.72" type="premium" depart="18.00" departPos="0">
        <walk edges="av0" arrivalPos="211.12"/>
        <stop lane="av0_0" endPos="211.12" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.73" type="premium" depart="18.25" departPos="0">
        <walk edges="av0" arrivalPos="210.83"/>
        <stop lane="av0_0" endPos="210.83" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.74" type="premium" depart="18.50" departPos="0">
        <walk edges="av0" arrivalPos="210.54"/>
        <stop lane="av0_0" endPos="210.54" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.75" type="premium" depart="18.75" departPos="0">
        <walk edges="av0" arrivalPos="210.25"/>
        <stop lane="av0_0" endPos="210.25" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.76" type="premium" depart="19.00" departPos="0">
        <walk edges="av0" arrivalPos="209.96"/>
        <stop lane="av0_0" endPos="209.96" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.77" type="premium" depart="19.25" departPos="0">
        <walk edges="av0" arrivalPos="209.67"/>
        <stop lane="av0_0" endPos="209.67" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.78" type="premium" depart="19.50" departPos="0">
        <walk edges="av0" arrivalPos="209.38"/>
        <stop lane="av0_0" endPos="209.38" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.79" type="premium" depart="19.75" departPos="0">
        <walk edges="av0" arrivalPos="209.09"/>
        <stop lane="av0_0" endPos="209.09" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.80" type="premium" depart="20.00" departPos="0">
        <walk edges="av0" arrivalPos="208.80"/>
        <stop lane="av0_0" endPos="208.80" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.81" type="premium" depart="20.25" departPos="0">
        <walk edges="av0" arrivalPos="208.51"/>
        <stop lane="av0_0" endPos="208.51" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.82" type="premium" depart="20.50" departPos="0">
        <walk edges="av0" arrivalPos="208.22"/>
        <stop lane="av0_0" endPos="208.22" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.83" type="premium" depart="20.75" departPos="0">
        <walk edges="av0" arrivalPos="207.93"/>
        <stop lane="av0_0" endPos="207.93" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.84" type="premium" depart="21.00" departPos="0">
        <walk edges="av0" arrivalPos="207.64"/>
        <stop lane="av0_0" endPos="207.64" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.85" type="premium" depart="21.25" departPos="0">
        <walk edges="av0" arrivalPos="207.35"/>
        <stop lane="av0_0" endPos="207.35" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.86" type="premium" depart="21.50" departPos="0">
        <walk edges="av0" arrivalPos="207.06"/>
        <stop lane="av0_0" endPos="207.06" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.87" type="premium" depart="21.75" departPos="0">
        <walk edges="av0" arrivalPos="206.77"/>
        <stop lane="av0_0" endPos="206.77" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.88" type="premium" depart="22.00" departPos="0">
        <walk edges="av0" arrivalPos="206.48"/>
        <stop lane="av0_0" endPos="206.48" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.89" type="premium" depart="22.25" departPos="0">
        <walk edges="av0" arrivalPos="206.19"/>
        <stop lane="av0_0" endPos="206.19" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.90" type="premium" depart="22.50" departPos="0">
        <walk edges="av0" arrivalPos="205.90"/>
        <stop lane="av0_0" endPos="205.90" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.91" type="premium" depart="22.75" departPos="0">
        <walk edges="av0" arrivalPos="205.61"/>
        <stop lane="av0_0" endPos="205.61" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.92" type="premium" depart="23.00" departPos="0">
        <walk edges="av0" arrivalPos="205.32"/>
        <stop lane="av0_0" endPos="205.32" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.93" type="premium" depart="23.25" departPos="0">
        <walk edges="av0" arrivalPos="205.03"/>
        <stop lane="av0_0" endPos="205.03" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.94" type="premium" depart="23.50" departPos="0">
        <walk edges="av0" arrivalPos="204.74"/>
        <stop lane="av0_0" endPos="204.74" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.95" type="premium" depart="23.75" departPos="0">
        <walk edges="av0" arrivalPos="204.45"/>
        <stop lane="av0_0" endPos="204.45" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.96" type="premium" depart="24.00" departPos="0">
        <walk edges="av0" arrivalPos="204.16"/>
        <stop lane="av0_0" endPos="204.16" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.97" type="premium" depart="24.25" departPos="0">
        <walk edges="av0" arrivalPos="203.87"/>
        <stop lane="av0_0" endPos="203.87" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.98" type="premium" depart="24.50" departPos="0">
        <walk edges="av0" arrivalPos="203.58"/>
        <stop lane="av0_0" endPos="203.58" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.99" type="premium" depart="24.75" departPos="0">
        <walk edges="av0" arrivalPos="203.29"/>
        <stop lane="av0_0" endPos="203.29" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.100" type="premium" depart="25.00" departPos="0">
        <walk edges="av0" arrivalPos="203.00"/>
        <stop lane="av0_0" endPos="203.00" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.101" type="premium" depart="25.25" departPos="0">
        <walk edges="av0" arrivalPos="202.71"/>
        <stop lane="av0_0" endPos="202.71" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.102" type="premium" depart="25.50" departPos="0">
        <walk edges="av0" arrivalPos="202.42"/>
        <stop lane="av0_0" endPos="202.42" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.103" type="premium" depart="25.75" departPos="0">
        <walk edges="av0" arrivalPos="202.13"/>
        <stop lane="av0_0" endPos="202.13" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.104" type="premium" depart="26.00" departPos="0">
        <walk edges="av0" arrivalPos="201.84"/>
        <stop lane="av0_0" endPos="201.84" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.105" type="premium" depart="26.25" departPos="0">
        <walk edges="av0" arrivalPos="201.55"/>
        <stop lane="av0_0" endPos="201.55" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.106" type="premium" depart="26.50" departPos="0">
        <walk edges="av0" arrivalPos="201.26"/>
        <stop lane="av0_0" endPos="201.26" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.107" type="premium" depart="26.75" departPos="0">
        <walk edges="av0" arrivalPos="200.97"/>
        <stop lane="av0_0" endPos="200.97" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.108" type="premium" depart="27.00" departPos="0">
        <walk edges="av0" arrivalPos="200.68"/>
        <stop lane="av0_0" endPos="200.68" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.109" type="premium" depart="27.25" departPos="0">
        <walk edges="av0" arrivalPos="200.39"/>
        <stop lane="av0_0" endPos="200.39" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.110" type="premium" depart="27.50" departPos="0">
        <walk edges="av0" arrivalPos="200.10"/>
        <stop lane="av0_0" endPos="200.10" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.111" type="premium" depart="27.75" departPos="0">
        <walk edges="av0" arrivalPos="199.81"/>
        <stop lane="av0_0" endPos="199.81" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.112" type="premium" depart="28.00" departPos="0">
        <walk edges="av0" arrivalPos="199.52"/>
        <stop lane="av0_0" endPos="199.52" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.113" type="premium" depart="28.25" departPos="0">
        <walk edges="av0" arrivalPos="199.23"/>
        <stop lane="av0_0" endPos="199.23" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.114" type="premium" depart="28.50" departPos="0">
        <walk edges="av0" arrivalPos="198.94"/>
        <stop lane="av0_0" endPos="198.94" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.115" type="premium" depart="28.75" departPos="0">
        <walk edges="av0" arrivalPos="198.65"/>
        <stop lane="av0_0" endPos="198.65" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.116" type="premium" depart="29.00" departPos="0">
        <walk edges="av0" arrivalPos="198.36"/>
        <stop lane="av0_0" endPos="198.36" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.117" type="premium" depart="29.25" departPos="0">
        <walk edges="av0" arrivalPos="198.07"/>
        <stop lane="av0_0" endPos="198.07" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.118" type="premium" depart="29.50" departPos="0">
        <walk edges="av0" arrivalPos="197.78"/>
        <stop lane="av0_0" endPos="197.78" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.119" type="premium" depart="29.75" departPos="0">
        <walk edges="av0" arrivalPos="197.49"/>
        <stop lane="av0_0" endPos="197.49" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.120" type="premium" depart="30.00" departPos="0">
        <walk edges="av0" arrivalPos="197.20"/>
        <stop lane="av0_0" endPos="197.20" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.121" type="premium" depart="30.25" departPos="0">
        <walk edges="av0" arrivalPos="196.91"/>
        <stop lane="av0_0" endPos="196.91" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.122" type="premium" depart="30.50" departPos="0">
        <walk edges="av0" arrivalPos="196.62"/>
        <stop lane="av0_0" endPos="196.62" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.123" type="premium" depart="30.75" departPos="0">
        <walk edges="av0" arrivalPos="196.33"/>
        <stop lane="av0_0" endPos="196.33" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.124" type="premium" depart="31.00" departPos="0">
        <walk edges="av0" arrivalPos="196.04"/>
        <stop lane="av0_0" endPos="196.04" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.125" type="premium" depart="31.25" departPos="0">
        <walk edges="av0" arrivalPos="195.75"/>
        <stop lane="av0_0" endPos="195.75" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.126" type="premium" depart="31.50" departPos="0">
        <walk edges="av0" arrivalPos="195.46"/>
        <stop lane="av0_0" endPos="195.46" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.127" type="premium" depart="31.75" departPos="0">
        <walk edges="av0" arrivalPos="195.17"/>
        <stop lane="av0_0" endPos="195.17" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.128" type="premium" depart="32.00" departPos="0">
        <walk edges="av0" arrivalPos="194.88"/>
        <stop lane="av0_0" endPos="194.88" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.129" type="premium" depart="32.25" departPos="0">
        <walk edges="av0" arrivalPos="194.59"/>
        <stop lane="av0_0" endPos="194.59" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.130" type="premium" depart="32.50" departPos="0">
        <walk edges="av0" arrivalPos="194.30"/>
        <stop lane="av0_0" endPos="194.30" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.131" type="premium" depart="32.75" departPos="0">
        <walk edges="av0" arrivalPos="194.01"/>
        <stop lane="av0_0" endPos="194.01" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.132" type="premium" depart="33.00" departPos="0">
        <walk edges="av0" arrivalPos="193.72"/>
        <stop lane="av0_0" endPos="193.72" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.133" type="premium" depart="33.25" departPos="0">
        <walk edges="av0" arrivalPos="193.43"/>
        <stop lane="av0_0" endPos="193.43" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.134" type="premium" depart="33.50" departPos="0">
        <walk edges="av0" arrivalPos="193.14"/>
        <stop lane="av0_0" endPos="193.14" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.135" type="premium" depart="33.75" departPos="0">
        <walk edges="av0" arrivalPos="192.85"/>
        <stop lane="av0_0" endPos="192.85" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.136" type="premium" depart="34.00" departPos="0">
        <walk edges="av0" arrivalPos="192.56"/>
        <stop lane="av0_0" endPos="192.56" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.137" type="premium" depart="34.25" departPos="0">
        <walk edges="av0" arrivalPos="192.27"/>
        <stop lane="av0_0" endPos="192.27" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.138" type="premium" depart="34.50" departPos="0">
        <walk edges="av0" arrivalPos="191.98"/>
        <stop lane="av0_0" endPos="191.98" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.139" type="premium" depart="34.75" departPos="0">
        <walk edges="av0" arrivalPos="191.69"/>
        <stop lane="av0_0" endPos="191.69" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.140" type="premium" depart="35.00" departPos="0">
        <walk edges="av0" arrivalPos="191.40"/>
        <stop lane="av0_0" endPos="191.40" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.141" type="premium" depart="35.25" departPos="0">
        <walk edges="av0" arrivalPos="191.11"/>
        <stop lane="av0_0" endPos="191.11" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.142" type="premium" depart="35.50" departPos="0">
        <walk edges="av0" arrivalPos="190.82"/>
        <stop lane="av0_0" endPos="190.82" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.143" type="premium" depart="35.75" departPos="0">
        <walk edges="av0" arrivalPos="190.53"/>
        <stop lane="av0_0" endPos="190.53" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.144" type="premium" depart="36.00" departPos="0">
        <walk edges="av0" arrivalPos="190.24"/>
        <stop lane="av0_0" endPos="190.24" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.145" type="premium" depart="36.25" departPos="0">
        <walk edges="av0" arrivalPos="189.95"/>
        <stop lane="av0_0" endPos="189.95" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.146" type="premium" depart="36.50" departPos="0">
        <walk edges="av0" arrivalPos="189.66"/>
        <stop lane="av0_0" endPos="189.66" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.147" type="premium" depart="36.75" departPos="0">
        <walk edges="av0" arrivalPos="189.37"/>
        <stop lane="av0_0" endPos="189.37" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.148" type="premium" depart="37.00" departPos="0">
        <walk edges="av0" arrivalPos="189.08"/>
        <stop lane="av0_0" endPos="189.08" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.149" type="premium" depart="37.25" departPos="0">
        <walk edges="av0" arrivalPos="188.79"/>
        <stop lane="av0_0" endPos="188.79" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.150" type="premium" depart="37.50" departPos="0">
        <walk edges="av0" arrivalPos="188.50"/>
        <stop lane="av0_0" endPos="188.50" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.151" type="premium" depart="37.75" departPos="0">
        <walk edges="av0" arrivalPos="188.21"/>
        <stop lane="av0_0" endPos="188.21" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.152" type="premium" depart="38.00" departPos="0">
        <walk edges="av0" arrivalPos="187.92"/>
        <stop lane="av0_0" endPos="187.92" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.153" type="premium" depart="38.25" departPos="0">
        <walk edges="av0" arrivalPos="187.63"/>
        <stop lane="av0_0" endPos="187.63" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.154" type="premium" depart="38.50" departPos="0">
        <walk edges="av0" arrivalPos="187.34"/>
        <stop lane="av0_0" endPos="187.34" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.155" type="premium" depart="38.75" departPos="0">
        <walk edges="av0" arrivalPos="187.05"/>
        <stop lane="av0_0" endPos="187.05" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.156" type="premium" depart="39.00" departPos="0">
        <walk edges="av0" arrivalPos="186.76"/>
        <stop lane="av0_0" endPos="186.76" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.157" type="premium" depart="39.25" departPos="0">
        <walk edges="av0" arrivalPos="186.47"/>
        <stop lane="av0_0" endPos="186.47" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.158" type="premium" depart="39.50" departPos="0">
        <walk edges="av0" arrivalPos="186.18"/>
        <stop lane="av0_0" endPos="186.18" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.159" type="premium" depart="39.75" departPos="0">
        <walk edges="av0" arrivalPos="185.89"/>
        <stop lane="av0_0" endPos="185.89" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.160" type="premium" depart="40.00" departPos="0">
        <walk edges="av0" arrivalPos="185.60"/>
        <stop lane="av0_0" endPos="185.60" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.161" type="premium" depart="40.25" departPos="0">
        <walk edges="av0" arrivalPos="185.31"/>
        <stop lane="av0_0" endPos="185.31" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.162" type="premium" depart="40.50" departPos="0">
        <walk edges="av0" arrivalPos="185.02"/>
        <stop lane="av0_0" endPos="185.02" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.163" type="premium" depart="40.75" departPos="0">
        <walk edges="av0" arrivalPos="184.73"/>
        <stop lane="av0_0" endPos="184.73" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.164" type="premium" depart="41.00" departPos="0">
        <walk edges="av0" arrivalPos="184.44"/>
        <stop lane="av0_0" endPos="184.44" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.165" type="premium" depart="41.25" departPos="0">
        <walk edges="av0" arrivalPos="184.15"/>
        <stop lane="av0_0" endPos="184.15" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.166" type="premium" depart="41.50" departPos="0">
        <walk edges="av0" arrivalPos="183.86"/>
        <stop lane="av0_0" endPos="183.86" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.167" type="premium" depart="41.75" departPos="0">
        <walk edges="av0" arrivalPos="183.57"/>
        <stop lane="av0_0" endPos="183.57" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.168" type="premium" depart="42.00" departPos="0">
        <walk edges="av0" arrivalPos="183.28"/>
        <stop lane="av0_0" endPos="183.28" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.169" type="premium" depart="42.25" departPos="0">
        <walk edges="av0" arrivalPos="182.99"/>
        <stop lane="av0_0" endPos="182.99" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.170" type="premium" depart="42.50" departPos="0">
        <walk edges="av0" arrivalPos="182.70"/>
        <stop lane="av0_0" endPos="182.70" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.171" type="premium" depart="42.75" departPos="0">
        <walk edges="av0" arrivalPos="182.41"/>
        <stop lane="av0_0" endPos="182.41" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.172" type="premium" depart="43.00" departPos="0">
        <walk edges="av0" arrivalPos="182.12"/>
        <stop lane="av0_0" endPos="182.12" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.173" type="premium" depart="43.25" departPos="0">
        <walk edges="av0" arrivalPos="181.83"/>
        <stop lane="av0_0" endPos="181.83" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.174" type="premium" depart="43.50" departPos="0">
        <walk edges="av0" arrivalPos="181.54"/>
        <stop lane="av0_0" endPos="181.54" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.175" type="premium" depart="43.75" departPos="0">
        <walk edges="av0" arrivalPos="181.25"/>
        <stop lane="av0_0" endPos="181.25" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.176" type="premium" depart="44.00" departPos="0">
        <walk edges="av0" arrivalPos="180.96"/>
        <stop lane="av0_0" endPos="180.96" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.177" type="premium" depart="44.25" departPos="0">
        <walk edges="av0" arrivalPos="180.67"/>
        <stop lane="av0_0" endPos="180.67" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.178" type="premium" depart="44.50" departPos="0">
        <walk edges="av0" arrivalPos="180.38"/>
        <stop lane="av0_0" endPos="180.38" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="premium.179" type="premium" depart="44.75" departPos="0">
        <walk edges="av0" arrivalPos="180.09"/>
        <stop lane="av0_0" endPos="180.09" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.0" type="regular" depart="45.00" departPos="0">
        <walk edges="av0" arrivalPos="179.80"/>
        <stop lane="av0_0" endPos="179.80" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.1" type="regular" depart="45.29" departPos="0">
        <walk edges="av0" arrivalPos="179.47"/>
        <stop lane="av0_0" endPos="179.47" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.2" type="regular" depart="45.57" departPos="0">
        <walk edges="av0" arrivalPos="179.14"/>
        <stop lane="av0_0" endPos="179.14" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.3" type="regular" depart="45.86" departPos="0">
        <walk edges="av0" arrivalPos="178.81"/>
        <stop lane="av0_0" endPos="178.81" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.4" type="regular" depart="46.14" departPos="0">
        <walk edges="av0" arrivalPos="178.47"/>
        <stop lane="av0_0" endPos="178.47" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.5" type="regular" depart="46.43" departPos="0">
        <walk edges="av0" arrivalPos="178.14"/>
        <stop lane="av0_0" endPos="178.14" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.6" type="regular" depart="46.71" departPos="0">
        <walk edges="av0" arrivalPos="177.81"/>
        <stop lane="av0_0" endPos="177.81" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.7" type="regular" depart="47.00" departPos="0">
        <walk edges="av0" arrivalPos="177.48"/>
        <stop lane="av0_0" endPos="177.48" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.8" type="regular" depart="47.29" departPos="0">
        <walk edges="av0" arrivalPos="177.15"/>
        <stop lane="av0_0" endPos="177.15" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.9" type="regular" depart="47.57" departPos="0">
        <walk edges="av0" arrivalPos="176.82"/>
        <stop lane="av0_0" endPos="176.82" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.10" type="regular" depart="47.86" departPos="0">
        <walk edges="av0" arrivalPos="176.49"/>
        <stop lane="av0_0" endPos="176.49" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.11" type="regular" depart="48.14" departPos="0">
        <walk edges="av0" arrivalPos="176.15"/>
        <stop lane="av0_0" endPos="176.15" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.12" type="regular" depart="48.43" departPos="0">
        <walk edges="av0" arrivalPos="175.82"/>
        <stop lane="av0_0" endPos="175.82" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.13" type="regular" depart="48.71" departPos="0">
        <walk edges="av0" arrivalPos="175.49"/>
        <stop lane="av0_0" endPos="175.49" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.14" type="regular" depart="49.00" departPos="0">
        <walk edges="av0" arrivalPos="175.16"/>
        <stop lane="av0_0" endPos="175.16" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.15" type="regular" depart="49.29" departPos="0">
        <walk edges="av0" arrivalPos="174.83"/>
        <stop lane="av0_0" endPos="174.83" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.16" type="regular" depart="49.57" departPos="0">
        <walk edges="av0" arrivalPos="174.50"/>
        <stop lane="av0_0" endPos="174.50" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.17" type="regular" depart="49.86" departPos="0">
        <walk edges="av0" arrivalPos="174.17"/>
        <stop lane="av0_0" endPos="174.17" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.18" type="regular" depart="50.14" departPos="0">
        <walk edges="av0" arrivalPos="173.83"/>
        <stop lane="av0_0" endPos="173.83" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.19" type="regular" depart="50.43" departPos="0">
        <walk edges="av0" arrivalPos="173.50"/>
        <stop lane="av0_0" endPos="173.50" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.20" type="regular" depart="50.71" departPos="0">
        <walk edges="av0" arrivalPos="173.17"/>
        <stop lane="av0_0" endPos="173.17" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.21" type="regular" depart="51.00" departPos="0">
        <walk edges="av0" arrivalPos="172.84"/>
        <stop lane="av0_0" endPos="172.84" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.22" type="regular" depart="51.29" departPos="0">
        <walk edges="av0" arrivalPos="172.51"/>
        <stop lane="av0_0" endPos="172.51" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.23" type="regular" depart="51.57" departPos="0">
        <walk edges="av0" arrivalPos="172.18"/>
        <stop lane="av0_0" endPos="172.18" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.24" type="regular" depart="51.86" departPos="0">
        <walk edges="av0" arrivalPos="171.85"/>
        <stop lane="av0_0" endPos="171.85" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.25" type="regular" depart="52.14" departPos="0">
        <walk edges="av0" arrivalPos="171.51"/>
        <stop lane="av0_0" endPos="171.51" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.26" type="regular" depart="52.43" departPos="0">
        <walk edges="av0" arrivalPos="171.18"/>
        <stop lane="av0_0" endPos="171.18" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.27" type="regular" depart="52.71" departPos="0">
        <walk edges="av0" arrivalPos="170.85"/>
        <stop lane="av0_0" endPos="170.85" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.28" type="regular" depart="53.00" departPos="0">
        <walk edges="av0" arrivalPos="170.52"/>
        <stop lane="av0_0" endPos="170.52" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.29" type="regular" depart="53.29" departPos="0">
        <walk edges="av0" arrivalPos="170.19"/>
        <stop lane="av0_0" endPos="170.19" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.30" type="regular" depart="53.57" departPos="0">
        <walk edges="av0" arrivalPos="169.86"/>
        <stop lane="av0_0" endPos="169.86" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.31" type="regular" depart="53.86" departPos="0">
        <walk edges="av0" arrivalPos="169.53"/>
        <stop lane="av0_0" endPos="169.53" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.32" type="regular" depart="54.14" departPos="0">
        <walk edges="av0" arrivalPos="169.19"/>
        <stop lane="av0_0" endPos="169.19" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.33" type="regular" depart="54.43" departPos="0">
        <walk edges="av0" arrivalPos="168.86"/>
        <stop lane="av0_0" endPos="168.86" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.34" type="regular" depart="54.71" departPos="0">
        <walk edges="av0" arrivalPos="168.53"/>
        <stop lane="av0_0" endPos="168.53" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.35" type="regular" depart="55.00" departPos="0">
        <walk edges="av0" arrivalPos="168.20"/>
        <stop lane="av0_0" endPos="168.20" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.36" type="regular" depart="55.29" departPos="0">
        <walk edges="av0" arrivalPos="167.87"/>
        <stop lane="av0_0" endPos="167.87" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.37" type="regular" depart="55.57" departPos="0">
        <walk edges="av0" arrivalPos="167.54"/>
        <stop lane="av0_0" endPos="167.54" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.38" type="regular" depart="55.86" departPos="0">
        <walk edges="av0" arrivalPos="167.21"/>
        <stop lane="av0_0" endPos="167.21" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.39" type="regular" depart="56.14" departPos="0">
        <walk edges="av0" arrivalPos="166.87"/>
        <stop lane="av0_0" endPos="166.87" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.40" type="regular" depart="56.43" departPos="0">
        <walk edges="av0" arrivalPos="166.54"/>
        <stop lane="av0_0" endPos="166.54" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.41" type="regular" depart="56.71" departPos="0">
        <walk edges="av0" arrivalPos="166.21"/>
        <stop lane="av0_0" endPos="166.21" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.42" type="regular" depart="57.00" departPos="0">
        <walk edges="av0" arrivalPos="165.88"/>
        <stop lane="av0_0" endPos="165.88" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.43" type="regular" depart="57.29" departPos="0">
        <walk edges="av0" arrivalPos="165.55"/>
        <stop lane="av0_0" endPos="165.55" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.44" type="regular" depart="57.57" departPos="0">
        <walk edges="av0" arrivalPos="165.22"/>
        <stop lane="av0_0" endPos="165.22" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.45" type="regular" depart="57.86" departPos="0">
        <walk edges="av0" arrivalPos="164.89"/>
        <stop lane="av0_0" endPos="164.89" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.46" type="regular" depart="58.14" departPos="0">
        <walk edges="av0" arrivalPos="164.55"/>
        <stop lane="av0_0" endPos="164.55" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.47" type="regular" depart="58.43" departPos="0">
        <walk edges="av0" arrivalPos="164.22"/>
        <stop lane="av0_0" endPos="164.22" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.48" type="regular" depart="58.71" departPos="0">
        <walk edges="av0" arrivalPos="163.89"/>
        <stop lane="av0_0" endPos="163.89" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.49" type="regular" depart="59.00" departPos="0">
        <walk edges="av0" arrivalPos="163.56"/>
        <stop lane="av0_0" endPos="163.56" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.50" type="regular" depart="59.29" departPos="0">
        <walk edges="av0" arrivalPos="163.23"/>
        <stop lane="av0_0" endPos="163.23" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.51" type="regular" depart="59.57" departPos="0">
        <walk edges="av0" arrivalPos="162.90"/>
        <stop lane="av0_0" endPos="162.90" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.52" type="regular" depart="59.86" departPos="0">
        <walk edges="av0" arrivalPos="162.57"/>
        <stop lane="av0_0" endPos="162.57" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.53" type="regular" depart="60.14" departPos="0">
        <walk edges="av0" arrivalPos="162.23"/>
        <stop lane="av0_0" endPos="162.23" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.54" type="regular" depart="60.43" departPos="0">
        <walk edges="av0" arrivalPos="161.90"/>
        <stop lane="av0_0" endPos="161.90" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.55" type="regular" depart="60.71" departPos="0">
        <walk edges="av0" arrivalPos="161.57"/>
        <stop lane="av0_0" endPos="161.57" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.56" type="regular" depart="61.00" departPos="0">
        <walk edges="av0" arrivalPos="161.24"/>
        <stop lane="av0_0" endPos="161.24" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.57" type="regular" depart="61.29" departPos="0">
        <walk edges="av0" arrivalPos="160.91"/>
        <stop lane="av0_0" endPos="160.91" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.58" type="regular" depart="61.57" departPos="0">
        <walk edges="av0" arrivalPos="160.58"/>
        <stop lane="av0_0" endPos="160.58" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.59" type="regular" depart="61.86" departPos="0">
        <walk edges="av0" arrivalPos="160.25"/>
        <stop lane="av0_0" endPos="160.25" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.60" type="regular" depart="62.14" departPos="0">
        <walk edges="av0" arrivalPos="159.91"/>
        <stop lane="av0_0" endPos="159.91" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.61" type="regular" depart="62.43" departPos="0">
        <walk edges="av0" arrivalPos="159.58"/>
        <stop lane="av0_0" endPos="159.58" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.62" type="regular" depart="62.71" departPos="0">
        <walk edges="av0" arrivalPos="159.25"/>
        <stop lane="av0_0" endPos="159.25" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.63" type="regular" depart="63.00" departPos="0">
        <walk edges="av0" arrivalPos="158.92"/>
        <stop lane="av0_0" endPos="158.92" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.64" type="regular" depart="63.29" departPos="0">
        <walk edges="av0" arrivalPos="158.59"/>
        <stop lane="av0_0" endPos="158.59" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.65" type="regular" depart="63.57" departPos="0">
        <walk edges="av0" arrivalPos="158.26"/>
        <stop lane="av0_0" endPos="158.26" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.66" type="regular" depart="63.86" departPos="0">
        <walk edges="av0" arrivalPos="157.93"/>
        <stop lane="av0_0" endPos="157.93" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.67" type="regular" depart="64.14" departPos="0">
        <walk edges="av0" arrivalPos="157.59"/>
        <stop lane="av0_0" endPos="157.59" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.68" type="regular" depart="64.43" departPos="0">
        <walk edges="av0" arrivalPos="157.26"/>
        <stop lane="av0_0" endPos="157.26" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.69" type="regular" depart="64.71" departPos="0">
        <walk edges="av0" arrivalPos="156.93"/>
        <stop lane="av0_0" endPos="156.93" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.70" type="regular" depart="65.00" departPos="0">
        <walk edges="av0" arrivalPos="156.60"/>
        <stop lane="av0_0" endPos="156.60" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.71" type="regular" depart="65.29" departPos="0">
        <walk edges="av0" arrivalPos="156.27"/>
        <stop lane="av0_0" endPos="156.27" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.72" type="regular" depart="65.57" departPos="0">
        <walk edges="av0" arrivalPos="155.94"/>
        <stop lane="av0_0" endPos="155.94" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.73" type="regular" depart="65.86" departPos="0">
        <walk edges="av0" arrivalPos="155.61"/>
        <stop lane="av0_0" endPos="155.61" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.74" type="regular" depart="66.14" departPos="0">
        <walk edges="av0" arrivalPos="155.27"/>
        <stop lane="av0_0" endPos="155.27" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.75" type="regular" depart="66.43" departPos="0">
        <walk edges="av0" arrivalPos="154.94"/>
        <stop lane="av0_0" endPos="154.94" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.76" type="regular" depart="66.71" departPos="0">
        <walk edges="av0" arrivalPos="154.61"/>
        <stop lane="av0_0" endPos="154.61" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.77" type="regular" depart="67.00" departPos="0">
        <walk edges="av0" arrivalPos="154.28"/>
        <stop lane="av0_0" endPos="154.28" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.78" type="regular" depart="67.29" departPos="0">
        <walk edges="av0" arrivalPos="153.95"/>
        <stop lane="av0_0" endPos="153.95" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.79" type="regular" depart="67.57" departPos="0">
        <walk edges="av0" arrivalPos="153.62"/>
        <stop lane="av0_0" endPos="153.62" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.80" type="regular" depart="67.86" departPos="0">
        <walk edges="av0" arrivalPos="153.29"/>
        <stop lane="av0_0" endPos="153.29" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.81" type="regular" depart="68.14" departPos="0">
        <walk edges="av0" arrivalPos="152.95"/>
        <stop lane="av0_0" endPos="152.95" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.82" type="regular" depart="68.43" departPos="0">
        <walk edges="av0" arrivalPos="152.62"/>
        <stop lane="av0_0" endPos="152.62" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.83" type="regular" depart="68.71" departPos="0">
        <walk edges="av0" arrivalPos="152.29"/>
        <stop lane="av0_0" endPos="152.29" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.84" type="regular" depart="69.00" departPos="0">
        <walk edges="av0" arrivalPos="151.96"/>
        <stop lane="av0_0" endPos="151.96" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.85" type="regular" depart="69.29" departPos="0">
        <walk edges="av0" arrivalPos="151.63"/>
        <stop lane="av0_0" endPos="151.63" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.86" type="regular" depart="69.57" departPos="0">
        <walk edges="av0" arrivalPos="151.30"/>
        <stop lane="av0_0" endPos="151.30" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.87" type="regular" depart="69.86" departPos="0">
        <walk edges="av0" arrivalPos="150.97"/>
        <stop lane="av0_0" endPos="150.97" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.88" type="regular" depart="70.14" departPos="0">
        <walk edges="av0" arrivalPos="150.63"/>
        <stop lane="av0_0" endPos="150.63" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.89" type="regular" depart="70.43" departPos="0">
        <walk edges="av0" arrivalPos="150.30"/>
        <stop lane="av0_0" endPos="150.30" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.90" type="regular" depart="70.71" departPos="0">
        <walk edges="av0" arrivalPos="149.97"/>
        <stop lane="av0_0" endPos="149.97" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.91" type="regular" depart="71.00" departPos="0">
        <walk edges="av0" arrivalPos="149.64"/>
        <stop lane="av0_0" endPos="149.64" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.92" type="regular" depart="71.29" departPos="0">
        <walk edges="av0" arrivalPos="149.31"/>
        <stop lane="av0_0" endPos="149.31" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.93" type="regular" depart="71.57" departPos="0">
        <walk edges="av0" arrivalPos="148.98"/>
        <stop lane="av0_0" endPos="148.98" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.94" type="regular" depart="71.86" departPos="0">
        <walk edges="av0" arrivalPos="148.65"/>
        <stop lane="av0_0" endPos="148.65" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.95" type="regular" depart="72.14" departPos="0">
        <walk edges="av0" arrivalPos="148.31"/>
        <stop lane="av0_0" endPos="148.31" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.96" type="regular" depart="72.43" departPos="0">
        <walk edges="av0" arrivalPos="147.98"/>
        <stop lane="av0_0" endPos="147.98" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.97" type="regular" depart="72.71" departPos="0">
        <walk edges="av0" arrivalPos="147.65"/>
        <stop lane="av0_0" endPos="147.65" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.98" type="regular" depart="73.00" departPos="0">
        <walk edges="av0" arrivalPos="147.32"/>
        <stop lane="av0_0" endPos="147.32" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.99" type="regular" depart="73.29" departPos="0">
        <walk edges="av0" arrivalPos="146.99"/>
        <stop lane="av0_0" endPos="146.99" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.100" type="regular" depart="73.57" departPos="0">
        <walk edges="av0" arrivalPos="146.66"/>
        <stop lane="av0_0" endPos="146.66" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.101" type="regular" depart="73.86" departPos="0">
        <walk edges="av0" arrivalPos="146.33"/>
        <stop lane="av0_0" endPos="146.33" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.102" type="regular" depart="74.14" departPos="0">
        <walk edges="av0" arrivalPos="145.99"/>
        <stop lane="av0_0" endPos="145.99" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.103" type="regular" depart="74.43" departPos="0">
        <walk edges="av0" arrivalPos="145.66"/>
        <stop lane="av0_0" endPos="145.66" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.104" type="regular" depart="74.71" departPos="0">
        <walk edges="av0" arrivalPos="145.33"/>
        <stop lane="av0_0" endPos="145.33" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.105" type="regular" depart="75.00" departPos="0">
        <walk edges="av0" arrivalPos="145.00"/>
        <stop lane="av0_0" endPos="145.00" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.106" type="regular" depart="75.29" departPos="0">
        <walk edges="av0" arrivalPos="144.67"/>
        <stop lane="av0_0" endPos="144.67" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.107" type="regular" depart="75.57" departPos="0">
        <walk edges="av0" arrivalPos="144.34"/>
        <stop lane="av0_0" endPos="144.34" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.108" type="regular" depart="75.86" departPos="0">
        <walk edges="av0" arrivalPos="144.01"/>
        <stop lane="av0_0" endPos="144.01" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.109" type="regular" depart="76.14" departPos="0">
        <walk edges="av0" arrivalPos="143.67"/>
        <stop lane="av0_0" endPos="143.67" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.110" type="regular" depart="76.43" departPos="0">
        <walk edges="av0" arrivalPos="143.34"/>
        <stop lane="av0_0" endPos="143.34" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.111" type="regular" depart="76.71" departPos="0">
        <walk edges="av0" arrivalPos="143.01"/>
        <stop lane="av0_0" endPos="143.01" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.112" type="regular" depart="77.00" departPos="0">
        <walk edges="av0" arrivalPos="142.68"/>
        <stop lane="av0_0" endPos="142.68" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.113" type="regular" depart="77.29" departPos="0">
        <walk edges="av0" arrivalPos="142.35"/>
        <stop lane="av0_0" endPos="142.35" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.114" type="regular" depart="77.57" departPos="0">
        <walk edges="av0" arrivalPos="142.02"/>
        <stop lane="av0_0" endPos="142.02" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.115" type="regular" depart="77.86" departPos="0">
        <walk edges="av0" arrivalPos="141.69"/>
        <stop lane="av0_0" endPos="141.69" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.116" type="regular" depart="78.14" departPos="0">
        <walk edges="av0" arrivalPos="141.35"/>
        <stop lane="av0_0" endPos="141.35" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.117" type="regular" depart="78.43" departPos="0">
        <walk edges="av0" arrivalPos="141.02"/>
        <stop lane="av0_0" endPos="141.02" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.118" type="regular" depart="78.71" departPos="0">
        <walk edges="av0" arrivalPos="140.69"/>
        <stop lane="av0_0" endPos="140.69" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.119" type="regular" depart="79.00" departPos="0">
        <walk edges="av0" arrivalPos="140.36"/>
        <stop lane="av0_0" endPos="140.36" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.120" type="regular" depart="79.29" departPos="0">
        <walk edges="av0" arrivalPos="140.03"/>
        <stop lane="av0_0" endPos="140.03" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.121" type="regular" depart="79.57" departPos="0">
        <walk edges="av0" arrivalPos="139.70"/>
        <stop lane="av0_0" endPos="139.70" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.122" type="regular" depart="79.86" departPos="0">
        <walk edges="av0" arrivalPos="139.37"/>
        <stop lane="av0_0" endPos="139.37" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.123" type="regular" depart="80.14" departPos="0">
        <walk edges="av0" arrivalPos="139.03"/>
        <stop lane="av0_0" endPos="139.03" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.124" type="regular" depart="80.43" departPos="0">
        <walk edges="av0" arrivalPos="138.70"/>
        <stop lane="av0_0" endPos="138.70" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.125" type="regular" depart="80.71" departPos="0">
        <walk edges="av0" arrivalPos="138.37"/>
        <stop lane="av0_0" endPos="138.37" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.126" type="regular" depart="81.00" departPos="0">
        <walk edges="av0" arrivalPos="138.04"/>
        <stop lane="av0_0" endPos="138.04" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.127" type="regular" depart="81.29" departPos="0">
        <walk edges="av0" arrivalPos="137.71"/>
        <stop lane="av0_0" endPos="137.71" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.128" type="regular" depart="81.57" departPos="0">
        <walk edges="av0" arrivalPos="137.38"/>
        <stop lane="av0_0" endPos="137.38" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.129" type="regular" depart="81.86" departPos="0">
        <walk edges="av0" arrivalPos="137.05"/>
        <stop lane="av0_0" endPos="137.05" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.130" type="regular" depart="82.14" departPos="0">
        <walk edges="av0" arrivalPos="136.71"/>
        <stop lane="av0_0" endPos="136.71" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.131" type="regular" depart="82.43" departPos="0">
        <walk edges="av0" arrivalPos="136.38"/>
        <stop lane="av0_0" endPos="136.38" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.132" type="regular" depart="82.71" departPos="0">
        <walk edges="av0" arrivalPos="136.05"/>
        <stop lane="av0_0" endPos="136.05" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.133" type="regular" depart="83.00" departPos="0">
        <walk edges="av0" arrivalPos="135.72"/>
        <stop lane="av0_0" endPos="135.72" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.134" type="regular" depart="83.29" departPos="0">
        <walk edges="av0" arrivalPos="135.39"/>
        <stop lane="av0_0" endPos="135.39" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.135" type="regular" depart="83.57" departPos="0">
        <walk edges="av0" arrivalPos="135.06"/>
        <stop lane="av0_0" endPos="135.06" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.136" type="regular" depart="83.86" departPos="0">
        <walk edges="av0" arrivalPos="134.73"/>
        <stop lane="av0_0" endPos="134.73" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.137" type="regular" depart="84.14" departPos="0">
        <walk edges="av0" arrivalPos="134.39"/>
        <stop lane="av0_0" endPos="134.39" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.138" type="regular" depart="84.43" departPos="0">
        <walk edges="av0" arrivalPos="134.06"/>
        <stop lane="av0_0" endPos="134.06" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.139" type="regular" depart="84.71" departPos="0">
        <walk edges="av0" arrivalPos="133.73"/>
        <stop lane="av0_0" endPos="133.73" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.140" type="regular" depart="85.00" departPos="0">
        <walk edges="av0" arrivalPos="133.40"/>
        <stop lane="av0_0" endPos="133.40" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.141" type="regular" depart="85.29" departPos="0">
        <walk edges="av0" arrivalPos="133.07"/>
        <stop lane="av0_0" endPos="133.07" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.142" type="regular" depart="85.57" departPos="0">
        <walk edges="av0" arrivalPos="132.74"/>
        <stop lane="av0_0" endPos="132.74" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.143" type="regular" depart="85.86" departPos="0">
        <walk edges="av0" arrivalPos="132.41"/>
        <stop lane="av0_0" endPos="132.41" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.144" type="regular" depart="86.14" departPos="0">
        <walk edges="av0" arrivalPos="132.07"/>
        <stop lane="av0_0" endPos="132.07" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.145" type="regular" depart="86.43" departPos="0">
        <walk edges="av0" arrivalPos="131.74"/>
        <stop lane="av0_0" endPos="131.74" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.146" type="regular" depart="86.71" departPos="0">
        <walk edges="av0" arrivalPos="131.41"/>
        <stop lane="av0_0" endPos="131.41" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.147" type="regular" depart="87.00" departPos="0">
        <walk edges="av0" arrivalPos="131.08"/>
        <stop lane="av0_0" endPos="131.08" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.148" type="regular" depart="87.29" departPos="0">
        <walk edges="av0" arrivalPos="130.75"/>
        <stop lane="av0_0" endPos="130.75" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.149" type="regular" depart="87.57" departPos="0">
        <walk edges="av0" arrivalPos="130.42"/>
        <stop lane="av0_0" endPos="130.42" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.150" type="regular" depart="87.86" departPos="0">
        <walk edges="av0" arrivalPos="130.09"/>
        <stop lane="av0_0" endPos="130.09" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.151" type="regular" depart="88.14" departPos="0">
        <walk edges="av0" arrivalPos="129.75"/>
        <stop lane="av0_0" endPos="129.75" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.152" type="regular" depart="88.43" departPos="0">
        <walk edges="av0" arrivalPos="129.42"/>
        <stop lane="av0_0" endPos="129.42" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.153" type="regular" depart="88.71" departPos="0">
        <walk edges="av0" arrivalPos="129.09"/>
        <stop lane="av0_0" endPos="129.09" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.154" type="regular" depart="89.00" departPos="0">
        <walk edges="av0" arrivalPos="128.76"/>
        <stop lane="av0_0" endPos="128.76" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.155" type="regular" depart="89.29" departPos="0">
        <walk edges="av0" arrivalPos="128.43"/>
        <stop lane="av0_0" endPos="128.43" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.156" type="regular" depart="89.57" departPos="0">
        <walk edges="av0" arrivalPos="128.10"/>
        <stop lane="av0_0" endPos="128.10" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.157" type="regular" depart="89.86" departPos="0">
        <walk edges="av0" arrivalPos="127.77"/>
        <stop lane="av0_0" endPos="127.77" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.158" type="regular" depart="90.14" departPos="0">
        <walk edges="av0" arrivalPos="127.43"/>
        <stop lane="av0_0" endPos="127.43" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.159" type="regular" depart="90.43" departPos="0">
        <walk edges="av0" arrivalPos="127.10"/>
        <stop lane="av0_0" endPos="127.10" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.160" type="regular" depart="90.71" departPos="0">
        <walk edges="av0" arrivalPos="126.77"/>
        <stop lane="av0_0" endPos="126.77" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.161" type="regular" depart="91.00" departPos="0">
        <walk edges="av0" arrivalPos="126.44"/>
        <stop lane="av0_0" endPos="126.44" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.162" type="regular" depart="91.29" departPos="0">
        <walk edges="av0" arrivalPos="126.11"/>
        <stop lane="av0_0" endPos="126.11" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.163" type="regular" depart="91.57" departPos="0">
        <walk edges="av0" arrivalPos="125.78"/>
        <stop lane="av0_0" endPos="125.78" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.164" type="regular" depart="91.86" departPos="0">
        <walk edges="av0" arrivalPos="125.45"/>
        <stop lane="av0_0" endPos="125.45" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.165" type="regular" depart="92.14" departPos="0">
        <walk edges="av0" arrivalPos="125.11"/>
        <stop lane="av0_0" endPos="125.11" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.166" type="regular" depart="92.43" departPos="0">
        <walk edges="av0" arrivalPos="124.78"/>
        <stop lane="av0_0" endPos="124.78" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.167" type="regular" depart="92.71" departPos="0">
        <walk edges="av0" arrivalPos="124.45"/>
        <stop lane="av0_0" endPos="124.45" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.168" type="regular" depart="93.00" departPos="0">
        <walk edges="av0" arrivalPos="124.12"/>
        <stop lane="av0_0" endPos="124.12" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.169" type="regular" depart="93.29" departPos="0">
        <walk edges="av0" arrivalPos="123.79"/>
        <stop lane="av0_0" endPos="123.79" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.170" type="regular" depart="93.57" departPos="0">
        <walk edges="av0" arrivalPos="123.46"/>
        <stop lane="av0_0" endPos="123.46" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.171" type="regular" depart="93.86" departPos="0">
        <walk edges="av0" arrivalPos="123.13"/>
        <stop lane="av0_0" endPos="123.13" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.172" type="regular" depart="94.14" departPos="0">
        <walk edges="av0" arrivalPos="122.79"/>
        <stop lane="av0_0" endPos="122.79" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.173" type="regular" depart="94.43" departPos="0">
        <walk edges="av0" arrivalPos="122.46"/>
        <stop lane="av0_0" endPos="122.46" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.174" type="regular" depart="94.71" departPos="0">
        <walk edges="av0" arrivalPos="122.13"/>
        <stop lane="av0_0" endPos="122.13" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.175" type="regular" depart="95.00" departPos="0">
        <walk edges="av0" arrivalPos="121.80"/>
        <stop lane="av0_0" endPos="121.80" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.176" type="regular" depart="95.29" departPos="0">
        <walk edges="av0" arrivalPos="121.47"/>
        <stop lane="av0_0" endPos="121.47" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.177" type="regular" depart="95.57" departPos="0">
        <walk edges="av0" arrivalPos="121.14"/>
        <stop lane="av0_0" endPos="121.14" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.178" type="regular" depart="95.86" departPos="0">
        <walk edges="av0" arrivalPos="120.81"/>
        <stop lane="av0_0" endPos="120.81" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.179" type="regular" depart="96.14" departPos="0">
        <walk edges="av0" arrivalPos="120.47"/>
        <stop lane="av0_0" endPos="120.47" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.180" type="regular" depart="96.43" departPos="0">
        <walk edges="av0" arrivalPos="120.14"/>
        <stop lane="av0_0" endPos="120.14" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.181" type="regular" depart="96.71" departPos="0">
        <walk edges="av0" arrivalPos="119.81"/>
        <stop lane="av0_0" endPos="119.81" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.182" type="regular" depart="97.00" departPos="0">
        <walk edges="av0" arrivalPos="119.48"/>
        <stop lane="av0_0" endPos="119.48" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.183" type="regular" depart="97.29" departPos="0">
        <walk edges="av0" arrivalPos="119.15"/>
        <stop lane="av0_0" endPos="119.15" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.184" type="regular" depart="97.57" departPos="0">
        <walk edges="av0" arrivalPos="118.82"/>
        <stop lane="av0_0" endPos="118.82" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.185" type="regular" depart="97.86" departPos="0">
        <walk edges="av0" arrivalPos="118.49"/>
        <stop lane="av0_0" endPos="118.49" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.186" type="regular" depart="98.14" departPos="0">
        <walk edges="av0" arrivalPos="118.15"/>
        <stop lane="av0_0" endPos="118.15" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.187" type="regular" depart="98.43" departPos="0">
        <walk edges="av0" arrivalPos="117.82"/>
        <stop lane="av0_0" endPos="117.82" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.188" type="regular" depart="98.71" departPos="0">
        <walk edges="av0" arrivalPos="117.49"/>
        <stop lane="av0_0" endPos="117.49" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.189" type="regular" depart="99.00" departPos="0">
        <walk edges="av0" arrivalPos="117.16"/>
        <stop lane="av0_0" endPos="117.16" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.190" type="regular" depart="99.29" departPos="0">
        <walk edges="av0" arrivalPos="116.83"/>
        <stop lane="av0_0" endPos="116.83" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.191" type="regular" depart="99.57" departPos="0">
        <walk edges="av0" arrivalPos="116.50"/>
        <stop lane="av0_0" endPos="116.50" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.192" type="regular" depart="99.86" departPos="0">
        <walk edges="av0" arrivalPos="116.17"/>
        <stop lane="av0_0" endPos="116.17" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.193" type="regular" depart="100.14" departPos="0">
        <walk edges="av0" arrivalPos="115.83"/>
        <stop lane="av0_0" endPos="115.83" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.194" type="regular" depart="100.43" departPos="0">
        <walk edges="av0" arrivalPos="115.50"/>
        <stop lane="av0_0" endPos="115.50" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.195" type="regular" depart="100.71" departPos="0">
        <walk edges="av0" arrivalPos="115.17"/>
        <stop lane="av0_0" endPos="115.17" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.196" type="regular" depart="101.00" departPos="0">
        <walk edges="av0" arrivalPos="114.84"/>
        <stop lane="av0_0" endPos="114.84" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.197" type="regular" depart="101.29" departPos="0">
        <walk edges="av0" arrivalPos="114.51"/>
        <stop lane="av0_0" endPos="114.51" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.198" type="regular" depart="101.57" departPos="0">
        <walk edges="av0" arrivalPos="114.18"/>
        <stop lane="av0_0" endPos="114.18" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.199" type="regular" depart="101.86" departPos="0">
        <walk edges="av0" arrivalPos="113.85"/>
        <stop lane="av0_0" endPos="113.85" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.200" type="regular" depart="102.14" departPos="0">
        <walk edges="av0" arrivalPos="113.51"/>
        <stop lane="av0_0" endPos="113.51" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.201" type="regular" depart="102.43" departPos="0">
        <walk edges="av0" arrivalPos="113.18"/>
        <stop lane="av0_0" endPos="113.18" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.202" type="regular" depart="102.71" departPos="0">
        <walk edges="av0" arrivalPos="112.85"/>
        <stop lane="av0_0" endPos="112.85" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.203" type="regular" depart="103.00" departPos="0">
        <walk edges="av0" arrivalPos="112.52"/>
        <stop lane="av0_0" endPos="112.52" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.204" type="regular" depart="103.29" departPos="0">
        <walk edges="av0" arrivalPos="112.19"/>
        <stop lane="av0_0" endPos="112.19" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.205" type="regular" depart="103.57" departPos="0">
        <walk edges="av0" arrivalPos="111.86"/>
        <stop lane="av0_0" endPos="111.86" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.206" type="regular" depart="103.86" departPos="0">
        <walk edges="av0" arrivalPos="111.53"/>
        <stop lane="av0_0" endPos="111.53" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.207" type="regular" depart="104.14" departPos="0">
        <walk edges="av0" arrivalPos="111.19"/>
        <stop lane="av0_0" endPos="111.19" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.208" type="regular" depart="104.43" departPos="0">
        <walk edges="av0" arrivalPos="110.86"/>
        <stop lane="av0_0" endPos="110.86" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.209" type="regular" depart="104.71" departPos="0">
        <walk edges="av0" arrivalPos="110.53"/>
        <stop lane="av0_0" endPos="110.53" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.210" type="regular" depart="105.00" departPos="0">
        <walk edges="av0" arrivalPos="110.20"/>
        <stop lane="av0_0" endPos="110.20" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.211" type="regular" depart="105.29" departPos="0">
        <walk edges="av0" arrivalPos="109.87"/>
        <stop lane="av0_0" endPos="109.87" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.212" type="regular" depart="105.57" departPos="0">
        <walk edges="av0" arrivalPos="109.54"/>
        <stop lane="av0_0" endPos="109.54" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.213" type="regular" depart="105.86" departPos="0">
        <walk edges="av0" arrivalPos="109.21"/>
        <stop lane="av0_0" endPos="109.21" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.214" type="regular" depart="106.14" departPos="0">
        <walk edges="av0" arrivalPos="108.87"/>
        <stop lane="av0_0" endPos="108.87" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.215" type="regular" depart="106.43" departPos="0">
        <walk edges="av0" arrivalPos="108.54"/>
        <stop lane="av0_0" endPos="108.54" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.216" type="regular" depart="106.71" departPos="0">
        <walk edges="av0" arrivalPos="108.21"/>
        <stop lane="av0_0" endPos="108.21" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.217" type="regular" depart="107.00" departPos="0">
        <walk edges="av0" arrivalPos="107.88"/>
        <stop lane="av0_0" endPos="107.88" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.218" type="regular" depart="107.29" departPos="0">
        <walk edges="av0" arrivalPos="107.55"/>
        <stop lane="av0_0" endPos="107.55" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.219" type="regular" depart="107.57" departPos="0">
        <walk edges="av0" arrivalPos="107.22"/>
        <stop lane="av0_0" endPos="107.22" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.220" type="regular" depart="107.86" departPos="0">
        <walk edges="av0" arrivalPos="106.89"/>
        <stop lane="av0_0" endPos="106.89" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.221" type="regular" depart="108.14" departPos="0">
        <walk edges="av0" arrivalPos="106.55"/>
        <stop lane="av0_0" endPos="106.55" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.222" type="regular" depart="108.43" departPos="0">
        <walk edges="av0" arrivalPos="106.22"/>
        <stop lane="av0_0" endPos="106.22" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.223" type="regular" depart="108.71" departPos="0">
        <walk edges="av0" arrivalPos="105.89"/>
        <stop lane="av0_0" endPos="105.89" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.224" type="regular" depart="109.00" departPos="0">
        <walk edges="av0" arrivalPos="105.56"/>
        <stop lane="av0_0" endPos="105.56" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.225" type="regular" depart="109.29" departPos="0">
        <walk edges="av0" arrivalPos="105.23"/>
        <stop lane="av0_0" endPos="105.23" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.226" type="regular" depart="109.57" departPos="0">
        <walk edges="av0" arrivalPos="104.90"/>
        <stop lane="av0_0" endPos="104.90" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.227" type="regular" depart="109.86" departPos="0">
        <walk edges="av0" arrivalPos="104.57"/>
        <stop lane="av0_0" endPos="104.57" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.228" type="regular" depart="110.14" departPos="0">
        <walk edges="av0" arrivalPos="104.23"/>
        <stop lane="av0_0" endPos="104.23" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.229" type="regular" depart="110.43" departPos="0">
        <walk edges="av0" arrivalPos="103.90"/>
        <stop lane="av0_0" endPos="103.90" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.230" type="regular" depart="110.71" departPos="0">
        <walk edges="av0" arrivalPos="103.57"/>
        <stop lane="av0_0" endPos="103.57" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.231" type="regular" depart="111.00" departPos="0">
        <walk edges="av0" arrivalPos="103.24"/>
        <stop lane="av0_0" endPos="103.24" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.232" type="regular" depart="111.29" departPos="0">
        <walk edges="av0" arrivalPos="102.91"/>
        <stop lane="av0_0" endPos="102.91" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.233" type="regular" depart="111.57" departPos="0">
        <walk edges="av0" arrivalPos="102.58"/>
        <stop lane="av0_0" endPos="102.58" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.234" type="regular" depart="111.86" departPos="0">
        <walk edges="av0" arrivalPos="102.25"/>
        <stop lane="av0_0" endPos="102.25" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.235" type="regular" depart="112.14" departPos="0">
        <walk edges="av0" arrivalPos="101.91"/>
        <stop lane="av0_0" endPos="101.91" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.236" type="regular" depart="112.43" departPos="0">
        <walk edges="av0" arrivalPos="101.58"/>
        <stop lane="av0_0" endPos="101.58" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.237" type="regular" depart="112.71" departPos="0">
        <walk edges="av0" arrivalPos="101.25"/>
        <stop lane="av0_0" endPos="101.25" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.238" type="regular" depart="113.00" departPos="0">
        <walk edges="av0" arrivalPos="100.92"/>
        <stop lane="av0_0" endPos="100.92" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.239" type="regular" depart="113.29" departPos="0">
        <walk edges="av0" arrivalPos="100.59"/>
        <stop lane="av0_0" endPos="100.59" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.240" type="regular" depart="113.57" departPos="0">
        <walk edges="av0" arrivalPos="100.26"/>
        <stop lane="av0_0" endPos="100.26" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.241" type="regular" depart="113.86" departPos="0">
        <walk edges="av0" arrivalPos="99.93"/>
        <stop lane="av0_0" endPos="99.93" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.242" type="regular" depart="114.14" departPos="0">
        <walk edges="av0" arrivalPos="99.59"/>
        <stop lane="av0_0" endPos="99.59" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.243" type="regular" depart="114.43" departPos="0">
        <walk edges="av0" arrivalPos="99.26"/>
        <stop lane="av0_0" endPos="99.26" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.244" type="regular" depart="114.71" departPos="0">
        <walk edges="av0" arrivalPos="98.93"/>
        <stop lane="av0_0" endPos="98.93" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.245" type="regular" depart="115.00" departPos="0">
        <walk edges="av0" arrivalPos="98.60"/>
        <stop lane="av0_0" endPos="98.60" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.246" type="regular" depart="115.29" departPos="0">
        <walk edges="av0" arrivalPos="98.27"/>
        <stop lane="av0_0" endPos="98.27" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.247" type="regular" depart="115.57" departPos="0">
        <walk edges="av0" arrivalPos="97.94"/>
        <stop lane="av0_0" endPos="97.94" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.248" type="regular" depart="115.86" departPos="0">
        <walk edges="av0" arrivalPos="97.61"/>
        <stop lane="av0_0" endPos="97.61" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.249" type="regular" depart="116.14" departPos="0">
        <walk edges="av0" arrivalPos="97.27"/>
        <stop lane="av0_0" endPos="97.27" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.250" type="regular" depart="116.43" departPos="0">
        <walk edges="av0" arrivalPos="96.94"/>
        <stop lane="av0_0" endPos="96.94" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.251" type="regular" depart="116.71" departPos="0">
        <walk edges="av0" arrivalPos="96.61"/>
        <stop lane="av0_0" endPos="96.61" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.252" type="regular" depart="117.00" departPos="0">
        <walk edges="av0" arrivalPos="96.28"/>
        <stop lane="av0_0" endPos="96.28" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.253" type="regular" depart="117.29" departPos="0">
        <walk edges="av0" arrivalPos="95.95"/>
        <stop lane="av0_0" endPos="95.95" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.254" type="regular" depart="117.57" departPos="0">
        <walk edges="av0" arrivalPos="95.62"/>
        <stop lane="av0_0" endPos="95.62" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.255" type="regular" depart="117.86" departPos="0">
        <walk edges="av0" arrivalPos="95.29"/>
        <stop lane="av0_0" endPos="95.29" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.256" type="regular" depart="118.14" departPos="0">
        <walk edges="av0" arrivalPos="94.95"/>
        <stop lane="av0_0" endPos="94.95" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.257" type="regular" depart="118.43" departPos="0">
        <walk edges="av0" arrivalPos="94.62"/>
        <stop lane="av0_0" endPos="94.62" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.258" type="regular" depart="118.71" departPos="0">
        <walk edges="av0" arrivalPos="94.29"/>
        <stop lane="av0_0" endPos="94.29" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.259" type="regular" depart="119.00" departPos="0">
        <walk edges="av0" arrivalPos="93.96"/>
        <stop lane="av0_0" endPos="93.96" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.260" type="regular" depart="119.29" departPos="0">
        <walk edges="av0" arrivalPos="93.63"/>
        <stop lane="av0_0" endPos="93.63" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.261" type="regular" depart="119.57" departPos="0">
        <walk edges="av0" arrivalPos="93.30"/>
        <stop lane="av0_0" endPos="93.30" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.262" type="regular" depart="119.86" departPos="0">
        <walk edges="av0" arrivalPos="92.97"/>
        <stop lane="av0_0" endPos="92.97" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.263" type="regular" depart="120.14" departPos="0">
        <walk edges="av0" arrivalPos="92.63"/>
        <stop lane="av0_0" endPos="92.63" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.264" type="regular" depart="120.43" departPos="0">
        <walk edges="av0" arrivalPos="92.30"/>
        <stop lane="av0_0" endPos="92.30" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.265" type="regular" depart="120.71" departPos="0">
        <walk edges="av0" arrivalPos="91.97"/>
        <stop lane="av0_0" endPos="91.97" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.266" type="regular" depart="121.00" departPos="0">
        <walk edges="av0" arrivalPos="91.64"/>
        <stop lane="av0_0" endPos="91.64" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.267" type="regular" depart="121.29" departPos="0">
        <walk edges="av0" arrivalPos="91.31"/>
        <stop lane="av0_0" endPos="91.31" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.268" type="regular" depart="121.57" departPos="0">
        <walk edges="av0" arrivalPos="90.98"/>
        <stop lane="av0_0" endPos="90.98" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.269" type="regular" depart="121.86" departPos="0">
        <walk edges="av0" arrivalPos="90.65"/>
        <stop lane="av0_0" endPos="90.65" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.270" type="regular" depart="122.14" departPos="0">
        <walk edges="av0" arrivalPos="90.31"/>
        <stop lane="av0_0" endPos="90.31" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.271" type="regular" depart="122.43" departPos="0">
        <walk edges="av0" arrivalPos="89.98"/>
        <stop lane="av0_0" endPos="89.98" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.272" type="regular" depart="122.71" departPos="0">
        <walk edges="av0" arrivalPos="89.65"/>
        <stop lane="av0_0" endPos="89.65" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.273" type="regular" depart="123.00" departPos="0">
        <walk edges="av0" arrivalPos="89.32"/>
        <stop lane="av0_0" endPos="89.32" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.274" type="regular" depart="123.29" departPos="0">
        <walk edges="av0" arrivalPos="88.99"/>
        <stop lane="av0_0" endPos="88.99" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.275" type="regular" depart="123.57" departPos="0">
        <walk edges="av0" arrivalPos="88.66"/>
        <stop lane="av0_0" endPos="88.66" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.276" type="regular" depart="123.86" departPos="0">
        <walk edges="av0" arrivalPos="88.33"/>
        <stop lane="av0_0" endPos="88.33" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.277" type="regular" depart="124.14" departPos="0">
        <walk edges="av0" arrivalPos="87.99"/>
        <stop lane="av0_0" endPos="87.99" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.278" type="regular" depart="124.43" departPos="0">
        <walk edges="av0" arrivalPos="87.66"/>
        <stop lane="av0_0" endPos="87.66" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.279" type="regular" depart="124.71" departPos="0">
        <walk edges="av0" arrivalPos="87.33"/>
        <stop lane="av0_0" endPos="87.33" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.280" type="regular" depart="125.00" departPos="0">
        <walk edges="av0" arrivalPos="87.00"/>
        <stop lane="av0_0" endPos="87.00" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.281" type="regular" depart="125.29" departPos="0">
        <walk edges="av0" arrivalPos="86.67"/>
        <stop lane="av0_0" endPos="86.67" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.282" type="regular" depart="125.57" departPos="0">
        <walk edges="av0" arrivalPos="86.34"/>
        <stop lane="av0_0" endPos="86.34" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.283" type="regular" depart="125.86" departPos="0">
        <walk edges="av0" arrivalPos="86.01"/>
        <stop lane="av0_0" endPos="86.01" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.284" type="regular" depart="126.14" departPos="0">
        <walk edges="av0" arrivalPos="85.67"/>
        <stop lane="av0_0" endPos="85.67" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.285" type="regular" depart="126.43" departPos="0">
        <walk edges="av0" arrivalPos="85.34"/>
        <stop lane="av0_0" endPos="85.34" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.286" type="regular" depart="126.71" departPos="0">
        <walk edges="av0" arrivalPos="85.01"/>
        <stop lane="av0_0" endPos="85.01" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.287" type="regular" depart="127.00" departPos="0">
        <walk edges="av0" arrivalPos="84.68"/>
        <stop lane="av0_0" endPos="84.68" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.288" type="regular" depart="127.29" departPos="0">
        <walk edges="av0" arrivalPos="84.35"/>
        <stop lane="av0_0" endPos="84.35" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.289" type="regular" depart="127.57" departPos="0">
        <walk edges="av0" arrivalPos="84.02"/>
        <stop lane="av0_0" endPos="84.02" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.290" type="regular" depart="127.86" departPos="0">
        <walk edges="av0" arrivalPos="83.69"/>
        <stop lane="av0_0" endPos="83.69" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.291" type="regular" depart="128.14" departPos="0">
        <walk edges="av0" arrivalPos="83.35"/>
        <stop lane="av0_0" endPos="83.35" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.292" type="regular" depart="128.43" departPos="0">
        <walk edges="av0" arrivalPos="83.02"/>
        <stop lane="av0_0" endPos="83.02" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.293" type="regular" depart="128.71" departPos="0">
        <walk edges="av0" arrivalPos="82.69"/>
        <stop lane="av0_0" endPos="82.69" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.294" type="regular" depart="129.00" departPos="0">
        <walk edges="av0" arrivalPos="82.36"/>
        <stop lane="av0_0" endPos="82.36" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.295" type="regular" depart="129.29" departPos="0">
        <walk edges="av0" arrivalPos="82.03"/>
        <stop lane="av0_0" endPos="82.03" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.296" type="regular" depart="129.57" departPos="0">
        <walk edges="av0" arrivalPos="81.70"/>
        <stop lane="av0_0" endPos="81.70" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.297" type="regular" depart="129.86" departPos="0">
        <walk edges="av0" arrivalPos="81.37"/>
        <stop lane="av0_0" endPos="81.37" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.298" type="regular" depart="130.14" departPos="0">
        <walk edges="av0" arrivalPos="81.03"/>
        <stop lane="av0_0" endPos="81.03" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.299" type="regular" depart="130.43" departPos="0">
        <walk edges="av0" arrivalPos="80.70"/>
        <stop lane="av0_0" endPos="80.70" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.300" type="regular" depart="130.71" departPos="0">
        <walk edges="av0" arrivalPos="80.37"/>
        <stop lane="av0_0" endPos="80.37" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.301" type="regular" depart="131.00" departPos="0">
        <walk edges="av0" arrivalPos="80.04"/>
        <stop lane="av0_0" endPos="80.04" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.302" type="regular" depart="131.29" departPos="0">
        <walk edges="av0" arrivalPos="79.71"/>
        <stop lane="av0_0" endPos="79.71" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.303" type="regular" depart="131.57" departPos="0">
        <walk edges="av0" arrivalPos="79.38"/>
        <stop lane="av0_0" endPos="79.38" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.304" type="regular" depart="131.86" departPos="0">
        <walk edges="av0" arrivalPos="79.05"/>
        <stop lane="av0_0" endPos="79.05" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.305" type="regular" depart="132.14" departPos="0">
        <walk edges="av0" arrivalPos="78.71"/>
        <stop lane="av0_0" endPos="78.71" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.306" type="regular" depart="132.43" departPos="0">
        <walk edges="av0" arrivalPos="78.38"/>
        <stop lane="av0_0" endPos="78.38" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.307" type="regular" depart="132.71" departPos="0">
        <walk edges="av0" arrivalPos="78.05"/>
        <stop lane="av0_0" endPos="78.05" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.308" type="regular" depart="133.00" departPos="0">
        <walk edges="av0" arrivalPos="77.72"/>
        <stop lane="av0_0" endPos="77.72" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.309" type="regular" depart="133.29" departPos="0">
        <walk edges="av0" arrivalPos="77.39"/>
        <stop lane="av0_0" endPos="77.39" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.310" type="regular" depart="133.57" departPos="0">
        <walk edges="av0" arrivalPos="77.06"/>
        <stop lane="av0_0" endPos="77.06" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.311" type="regular" depart="133.86" departPos="0">
        <walk edges="av0" arrivalPos="76.73"/>
        <stop lane="av0_0" endPos="76.73" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.312" type="regular" depart="134.14" departPos="0">
        <walk edges="av0" arrivalPos="76.39"/>
        <stop lane="av0_0" endPos="76.39" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.313" type="regular" depart="134.43" departPos="0">
        <walk edges="av0" arrivalPos="76.06"/>
        <stop lane="av0_0" endPos="76.06" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.314" type="regular" depart="134.71" departPos="0">
        <walk edges="av0" arrivalPos="75.73"/>
        <stop lane="av0_0" endPos="75.73" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.315" type="regular" depart="135.00" departPos="0">
        <walk edges="av0" arrivalPos="75.40"/>
        <stop lane="av0_0" endPos="75.40" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.316" type="regular" depart="135.29" departPos="0">
        <walk edges="av0" arrivalPos="75.07"/>
        <stop lane="av0_0" endPos="75.07" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.317" type="regular" depart="135.57" departPos="0">
        <walk edges="av0" arrivalPos="74.74"/>
        <stop lane="av0_0" endPos="74.74" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.318" type="regular" depart="135.86" departPos="0">
        <walk edges="av0" arrivalPos="74.41"/>
        <stop lane="av0_0" endPos="74.41" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.319" type="regular" depart="136.14" departPos="0">
        <walk edges="av0" arrivalPos="74.07"/>
        <stop lane="av0_0" endPos="74.07" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.320" type="regular" depart="136.43" departPos="0">
        <walk edges="av0" arrivalPos="73.74"/>
        <stop lane="av0_0" endPos="73.74" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.321" type="regular" depart="136.71" departPos="0">
        <walk edges="av0" arrivalPos="73.41"/>
        <stop lane="av0_0" endPos="73.41" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.322" type="regular" depart="137.00" departPos="0">
        <walk edges="av0" arrivalPos="73.08"/>
        <stop lane="av0_0" endPos="73.08" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.323" type="regular" depart="137.29" departPos="0">
        <walk edges="av0" arrivalPos="72.75"/>
        <stop lane="av0_0" endPos="72.75" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.324" type="regular" depart="137.57" departPos="0">
        <walk edges="av0" arrivalPos="72.42"/>
        <stop lane="av0_0" endPos="72.42" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.325" type="regular" depart="137.86" departPos="0">
        <walk edges="av0" arrivalPos="72.09"/>
        <stop lane="av0_0" endPos="72.09" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.326" type="regular" depart="138.14" departPos="0">
        <walk edges="av0" arrivalPos="71.75"/>
        <stop lane="av0_0" endPos="71.75" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.327" type="regular" depart="138.43" departPos="0">
        <walk edges="av0" arrivalPos="71.42"/>
        <stop lane="av0_0" endPos="71.42" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.328" type="regular" depart="138.71" departPos="0">
        <walk edges="av0" arrivalPos="71.09"/>
        <stop lane="av0_0" endPos="71.09" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.329" type="regular" depart="139.00" departPos="0">
        <walk edges="av0" arrivalPos="70.76"/>
        <stop lane="av0_0" endPos="70.76" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.330" type="regular" depart="139.29" departPos="0">
        <walk edges="av0" arrivalPos="70.43"/>
        <stop lane="av0_0" endPos="70.43" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.331" type="regular" depart="139.57" departPos="0">
        <walk edges="av0" arrivalPos="70.10"/>
        <stop lane="av0_0" endPos="70.10" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.332" type="regular" depart="139.86" departPos="0">
        <walk edges="av0" arrivalPos="69.77"/>
        <stop lane="av0_0" endPos="69.77" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.333" type="regular" depart="140.14" departPos="0">
        <walk edges="av0" arrivalPos="69.43"/>
        <stop lane="av0_0" endPos="69.43" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.334" type="regular" depart="140.43" departPos="0">
        <walk edges="av0" arrivalPos="69.10"/>
        <stop lane="av0_0" endPos="69.10" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.335" type="regular" depart="140.71" departPos="0">
        <walk edges="av0" arrivalPos="68.77"/>
        <stop lane="av0_0" endPos="68.77" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.336" type="regular" depart="141.00" departPos="0">
        <walk edges="av0" arrivalPos="68.44"/>
        <stop lane="av0_0" endPos="68.44" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.337" type="regular" depart="141.29" departPos="0">
        <walk edges="av0" arrivalPos="68.11"/>
        <stop lane="av0_0" endPos="68.11" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.338" type="regular" depart="141.57" departPos="0">
        <walk edges="av0" arrivalPos="67.78"/>
        <stop lane="av0_0" endPos="67.78" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.339" type="regular" depart="141.86" departPos="0">
        <walk edges="av0" arrivalPos="67.45"/>
        <stop lane="av0_0" endPos="67.45" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.340" type="regular" depart="142.14" departPos="0">
        <walk edges="av0" arrivalPos="67.11"/>
        <stop lane="av0_0" endPos="67.11" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.341" type="regular" depart="142.43" departPos="0">
        <walk edges="av0" arrivalPos="66.78"/>
        <stop lane="av0_0" endPos="66.78" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.342" type="regular" depart="142.71" departPos="0">
        <walk edges="av0" arrivalPos="66.45"/>
        <stop lane="av0_0" endPos="66.45" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.343" type="regular" depart="143.00" departPos="0">
        <walk edges="av0" arrivalPos="66.12"/>
        <stop lane="av0_0" endPos="66.12" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.344" type="regular" depart="143.29" departPos="0">
        <walk edges="av0" arrivalPos="65.79"/>
        <stop lane="av0_0" endPos="65.79" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.345" type="regular" depart="143.57" departPos="0">
        <walk edges="av0" arrivalPos="65.46"/>
        <stop lane="av0_0" endPos="65.46" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.346" type="regular" depart="143.86" departPos="0">
        <walk edges="av0" arrivalPos="65.13"/>
        <stop lane="av0_0" endPos="65.13" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.347" type="regular" depart="144.14" departPos="0">
        <walk edges="av0" arrivalPos="64.79"/>
        <stop lane="av0_0" endPos="64.79" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.348" type="regular" depart="144.43" departPos="0">
        <walk edges="av0" arrivalPos="64.46"/>
        <stop lane="av0_0" endPos="64.46" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.349" type="regular" depart="144.71" departPos="0">
        <walk edges="av0" arrivalPos="64.13"/>
        <stop lane="av0_0" endPos="64.13" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.350" type="regular" depart="145.00" departPos="0">
        <walk edges="av0" arrivalPos="63.80"/>
        <stop lane="av0_0" endPos="63.80" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.351" type="regular" depart="145.29" departPos="0">
        <walk edges="av0" arrivalPos="63.47"/>
        <stop lane="av0_0" endPos="63.47" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.352" type="regular" depart="145.57" departPos="0">
        <walk edges="av0" arrivalPos="63.14"/>
        <stop lane="av0_0" endPos="63.14" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.353" type="regular" depart="145.86" departPos="0">
        <walk edges="av0" arrivalPos="62.81"/>
        <stop lane="av0_0" endPos="62.81" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.354" type="regular" depart="146.14" departPos="0">
        <walk edges="av0" arrivalPos="62.47"/>
        <stop lane="av0_0" endPos="62.47" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.355" type="regular" depart="146.43" departPos="0">
        <walk edges="av0" arrivalPos="62.14"/>
        <stop lane="av0_0" endPos="62.14" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.356" type="regular" depart="146.71" departPos="0">
        <walk edges="av0" arrivalPos="61.81"/>
        <stop lane="av0_0" endPos="61.81" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.357" type="regular" depart="147.00" departPos="0">
        <walk edges="av0" arrivalPos="61.48"/>
        <stop lane="av0_0" endPos="61.48" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.358" type="regular" depart="147.29" departPos="0">
        <walk edges="av0" arrivalPos="61.15"/>
        <stop lane="av0_0" endPos="61.15" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.359" type="regular" depart="147.57" departPos="0">
        <walk edges="av0" arrivalPos="60.82"/>
        <stop lane="av0_0" endPos="60.82" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.360" type="regular" depart="147.86" departPos="0">
        <walk edges="av0" arrivalPos="60.49"/>
        <stop lane="av0_0" endPos="60.49" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.361" type="regular" depart="148.14" departPos="0">
        <walk edges="av0" arrivalPos="60.15"/>
        <stop lane="av0_0" endPos="60.15" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.362" type="regular" depart="148.43" departPos="0">
        <walk edges="av0" arrivalPos="59.82"/>
        <stop lane="av0_0" endPos="59.82" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.363" type="regular" depart="148.71" departPos="0">
        <walk edges="av0" arrivalPos="59.49"/>
        <stop lane="av0_0" endPos="59.49" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.364" type="regular" depart="149.00" departPos="0">
        <walk edges="av0" arrivalPos="59.16"/>
        <stop lane="av0_0" endPos="59.16" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.365" type="regular" depart="149.29" departPos="0">
        <walk edges="av0" arrivalPos="58.83"/>
        <stop lane="av0_0" endPos="58.83" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.366" type="regular" depart="149.57" departPos="0">
        <walk edges="av0" arrivalPos="58.50"/>
        <stop lane="av0_0" endPos="58.50" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.367" type="regular" depart="149.86" departPos="0">
        <walk edges="av0" arrivalPos="58.17"/>
        <stop lane="av0_0" endPos="58.17" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.368" type="regular" depart="150.14" departPos="0">
        <walk edges="av0" arrivalPos="57.83"/>
        <stop lane="av0_0" endPos="57.83" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.369" type="regular" depart="150.43" departPos="0">
        <walk edges="av0" arrivalPos="57.50"/>
        <stop lane="av0_0" endPos="57.50" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.370" type="regular" depart="150.71" departPos="0">
        <walk edges="av0" arrivalPos="57.17"/>
        <stop lane="av0_0" endPos="57.17" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.371" type="regular" depart="151.00" departPos="0">
        <walk edges="av0" arrivalPos="56.84"/>
        <stop lane="av0_0" endPos="56.84" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.372" type="regular" depart="151.29" departPos="0">
        <walk edges="av0" arrivalPos="56.51"/>
        <stop lane="av0_0" endPos="56.51" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.373" type="regular" depart="151.57" departPos="0">
        <walk edges="av0" arrivalPos="56.18"/>
        <stop lane="av0_0" endPos="56.18" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.374" type="regular" depart="151.86" departPos="0">
        <walk edges="av0" arrivalPos="55.85"/>
        <stop lane="av0_0" endPos="55.85" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.375" type="regular" depart="152.14" departPos="0">
        <walk edges="av0" arrivalPos="55.51"/>
        <stop lane="av0_0" endPos="55.51" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.376" type="regular" depart="152.43" departPos="0">
        <walk edges="av0" arrivalPos="55.18"/>
        <stop lane="av0_0" endPos="55.18" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.377" type="regular" depart="152.71" departPos="0">
        <walk edges="av0" arrivalPos="54.85"/>
        <stop lane="av0_0" endPos="54.85" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.378" type="regular" depart="153.00" departPos="0">
        <walk edges="av0" arrivalPos="54.52"/>
        <stop lane="av0_0" endPos="54.52" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.379" type="regular" depart="153.29" departPos="0">
        <walk edges="av0" arrivalPos="54.19"/>
        <stop lane="av0_0" endPos="54.19" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.380" type="regular" depart="153.57" departPos="0">
        <walk edges="av0" arrivalPos="53.86"/>
        <stop lane="av0_0" endPos="53.86" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.381" type="regular" depart="153.86" departPos="0">
        <walk edges="av0" arrivalPos="53.53"/>
        <stop lane="av0_0" endPos="53.53" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.382" type="regular" depart="154.14" departPos="0">
        <walk edges="av0" arrivalPos="53.19"/>
        <stop lane="av0_0" endPos="53.19" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.383" type="regular" depart="154.43" departPos="0">
        <walk edges="av0" arrivalPos="52.86"/>
        <stop lane="av0_0" endPos="52.86" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.384" type="regular" depart="154.71" departPos="0">
        <walk edges="av0" arrivalPos="52.53"/>
        <stop lane="av0_0" endPos="52.53" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.385" type="regular" depart="155.00" departPos="0">
        <walk edges="av0" arrivalPos="52.20"/>
        <stop lane="av0_0" endPos="52.20" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.386" type="regular" depart="155.29" departPos="0">
        <walk edges="av0" arrivalPos="51.87"/>
        <stop lane="av0_0" endPos="51.87" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.387" type="regular" depart="155.57" departPos="0">
        <walk edges="av0" arrivalPos="51.54"/>
        <stop lane="av0_0" endPos="51.54" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.388" type="regular" depart="155.86" departPos="0">
        <walk edges="av0" arrivalPos="51.21"/>
        <stop lane="av0_0" endPos="51.21" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.389" type="regular" depart="156.14" departPos="0">
        <walk edges="av0" arrivalPos="50.87"/>
        <stop lane="av0_0" endPos="50.87" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.390" type="regular" depart="156.43" departPos="0">
        <walk edges="av0" arrivalPos="50.54"/>
        <stop lane="av0_0" endPos="50.54" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.391" type="regular" depart="156.71" departPos="0">
        <walk edges="av0" arrivalPos="50.21"/>
        <stop lane="av0_0" endPos="50.21" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.392" type="regular" depart="157.00" departPos="0">
        <walk edges="av0" arrivalPos="49.88"/>
        <stop lane="av0_0" endPos="49.88" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.393" type="regular" depart="157.29" departPos="0">
        <walk edges="av0" arrivalPos="49.55"/>
        <stop lane="av0_0" endPos="49.55" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.394" type="regular" depart="157.57" departPos="0">
        <walk edges="av0" arrivalPos="49.22"/>
        <stop lane="av0_0" endPos="49.22" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.395" type="regular" depart="157.86" departPos="0">
        <walk edges="av0" arrivalPos="48.89"/>
        <stop lane="av0_0" endPos="48.89" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.396" type="regular" depart="158.14" departPos="0">
        <walk edges="av0" arrivalPos="48.55"/>
        <stop lane="av0_0" endPos="48.55" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.397" type="regular" depart="158.43" departPos="0">
        <walk edges="av0" arrivalPos="48.22"/>
        <stop lane="av0_0" endPos="48.22" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.398" type="regular" depart="158.71" departPos="0">
        <walk edges="av0" arrivalPos="47.89"/>
        <stop lane="av0_0" endPos="47.89" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.399" type="regular" depart="159.00" departPos="0">
        <walk edges="av0" arrivalPos="47.56"/>
        <stop lane="av0_0" endPos="47.56" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.400" type="regular" depart="159.29" departPos="0">
        <walk edges="av0" arrivalPos="47.23"/>
        <stop lane="av0_0" endPos="47.23" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.401" type="regular" depart="159.57" departPos="0">
        <walk edges="av0" arrivalPos="46.90"/>
        <stop lane="av0_0" endPos="46.90" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.402" type="regular" depart="159.86" departPos="0">
        <walk edges="av0" arrivalPos="46.57"/>
        <stop lane="av0_0" endPos="46.57" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.403" type="regular" depart="160.14" departPos="0">
        <walk edges="av0" arrivalPos="46.23"/>
        <stop lane="av0_0" endPos="46.23" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.404" type="regular" depart="160.43" departPos="0">
        <walk edges="av0" arrivalPos="45.90"/>
        <stop lane="av0_0" endPos="45.90" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.405" type="regular" depart="160.71" departPos="0">
        <walk edges="av0" arrivalPos="45.57"/>
        <stop lane="av0_0" endPos="45.57" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.406" type="regular" depart="161.00" departPos="0">
        <walk edges="av0" arrivalPos="45.24"/>
        <stop lane="av0_0" endPos="45.24" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.407" type="regular" depart="161.29" departPos="0">
        <walk edges="av0" arrivalPos="44.91"/>
        <stop lane="av0_0" endPos="44.91" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.408" type="regular" depart="161.57" departPos="0">
        <walk edges="av0" arrivalPos="44.58"/>
        <stop lane="av0_0" endPos="44.58" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.409" type="regular" depart="161.86" departPos="0">
        <walk edges="av0" arrivalPos="44.25"/>
        <stop lane="av0_0" endPos="44.25" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.410" type="regular" depart="162.14" departPos="0">
        <walk edges="av0" arrivalPos="43.91"/>
        <stop lane="av0_0" endPos="43.91" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.411" type="regular" depart="162.43" departPos="0">
        <walk edges="av0" arrivalPos="43.58"/>
        <stop lane="av0_0" endPos="43.58" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.412" type="regular" depart="162.71" departPos="0">
        <walk edges="av0" arrivalPos="43.25"/>
        <stop lane="av0_0" endPos="43.25" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.413" type="regular" depart="163.00" departPos="0">
        <walk edges="av0" arrivalPos="42.92"/>
        <stop lane="av0_0" endPos="42.92" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.414" type="regular" depart="163.29" departPos="0">
        <walk edges="av0" arrivalPos="42.59"/>
        <stop lane="av0_0" endPos="42.59" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.415" type="regular" depart="163.57" departPos="0">
        <walk edges="av0" arrivalPos="42.26"/>
        <stop lane="av0_0" endPos="42.26" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.416" type="regular" depart="163.86" departPos="0">
        <walk edges="av0" arrivalPos="41.93"/>
        <stop lane="av0_0" endPos="41.93" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.417" type="regular" depart="164.14" departPos="0">
        <walk edges="av0" arrivalPos="41.59"/>
        <stop lane="av0_0" endPos="41.59" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.418" type="regular" depart="164.43" departPos="0">
        <walk edges="av0" arrivalPos="41.26"/>
        <stop lane="av0_0" endPos="41.26" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
    <person id="regular.419" type="regular" depart="164.71" departPos="0">
        <walk edges="av0" arrivalPos="40.93"/>
        <stop lane="av0_0" endPos="40.93" duration="60"/>
        <walk edges="av0 av1 av2 av3" arrivalPos="-1"/>
    </person>
</routes>
