<?xml version="1.0" encoding="UTF-8" standalone="yes"?>
<ndm>
    <oem id="CCSDS_OEM_VERS" version="2.0">
        <header>
            <CREATION_DATE>2021-288T20:03:49.124Z</CREATION_DATE>
            <ORIGINATOR>JSC</ORIGINATOR>
        </header>
        <body>
            <segment>
                <metadata>
                    <OBJECT_NAME>ISS</OBJECT_NAME>
                    <OBJECT_ID>1998-067-A</OBJECT_ID>
                    <CENTER_NAME>EARTH</CENTER_NAME>
                    <REF_FRAME>EME2000</REF_FRAME>
                    <TIME_SYSTEM>UTC</TIME_SYSTEM>
                    <START_TIME>2021-288T12:58:39.498Z</START_TIME>
                    <STOP_TIME>2021-303T12:58:39.498Z</STOP_TIME>
                </metadata>
                <data>
                    <COMMENT>Units are in kg and m^2</COMMENT>
                    <COMMENT>MASS=454410.00</COMMENT>
                    <COMMENT>DRAG_AREA=1451.80</COMMENT>
                    <COMMENT>DRAG_COEFF=1.45</COMMENT>
                    <COMMENT>SOLAR_RAD_AREA=0.00</COMMENT>
                    <COMMENT>SOLAR_RAD_COEFF=0.00</COMMENT>
                    <COMMENT>Orbits start at the ascending node epoch </COMMENT>
                    <COMMENT>ISS first asc. node: EPOCH = 2021-10-15T13:18:31.032 $ ORBIT = 2724 $ LAN(DEG) = -116.36968</COMMENT>
                    <COMMENT>ISS last asc. node : EPOCH = 2021-10-30T12:35:00.165 $ ORBIT = 2956 $ LAN(DEG) = 165.73531</COMMENT>
                    <COMMENT>Begin sequence of events</COMMENT>
                    <COMMENT>TRAJECTORY EVENT SUMMARY:</COMMENT>
                    <COMMENT></COMMENT>
                    <COMMENT>|       EVENT        |       TIG        | ORB |   DV    |   HA    |   HP    |</COMMENT>
                    <COMMENT>|                    |       GMT        |     |   M/S   |   KM    |   KM    |</COMMENT>
                    <COMMENT>|                    |                  |     |  (F/S)  |  (NM)   |  (NM)   |</COMMENT>
                    <COMMENT>=============================================================================</COMMENT>
                    <COMMENT> 64S Undock            290:01:13:00.000             0.0     428.7     411.8</COMMENT>
                    <COMMENT>                                                   (0.0)   (231.5)   (222.3)</COMMENT>
                    <COMMENT></COMMENT>
                    <COMMENT> 78P_relo              293:23:42:30.000             0.0     428.4     412.0</COMMENT>
                    <COMMENT>                                                   (0.0)   (231.3)   (222.4)</COMMENT>
                    <COMMENT></COMMENT>
                    <COMMENT> 78P_relo              295:04:31:19.000             0.0     428.1     412.2</COMMENT>
                    <COMMENT>                                                   (0.0)   (231.1)   (222.6)</COMMENT>
                    <COMMENT></COMMENT>
                    <COMMENT> 79P Launch            301:00:00:32.000             0.0     427.5     412.5</COMMENT>
                    <COMMENT>                                                   (0.0)   (230.8)   (222.8)</COMMENT>
                    <COMMENT></COMMENT>
                    <COMMENT> 79P Docking           303:01:33:30.000             0.0     427.0     412.8</COMMENT>
                    <COMMENT>                                                   (0.0)   (230.6)   (222.9)</COMMENT>
                    <COMMENT></COMMENT>
                    <COMMENT> SpX Crew-3 Launch     303:06:43:42.000             0.0     427.3     412.7</COMMENT>
                    <COMMENT>                                                   (0.0)   (230.7)   (222.9)</COMMENT>
                    <COMMENT></COMMENT>
                    <COMMENT>=============================================================================</COMMENT>
                    <COMMENT>End sequence of events</COMMENT>
                    <stateVector>
                        <EPOCH>2021-288T12:58:39.498Z</EPOCH>
                        <X units="km">3453.5017309999998</X>
                        <Y units="km">2708.57141</Y>
                        <Z units="km">-5201.9535340000002</Z>
                        <X_DOT units="km/s">-3.2493311321</X_DOT>
                        <Y_DOT units="km/s">6.7831118835620003</Y_DOT>
                        <Z_DOT units="km/s">1.3748291049050001</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-288T13:58:39.498Z</EPOCH>
                        <X units="km">177.10293821467599</X>
                        <Y units="km">-6431.4521736543902</Y>
                        <Z units="km">2184.4228955068002</Z>
                        <X_DOT units="km/s">5.0585607193077804</X_DOT>
                        <Y_DOT units="km/s">-1.7357619508681299</Y_DOT>
                        <Z_DOT units="km/s">-5.4896412715403198</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-288T14:58:39.498Z</EPOCH>
                        <X units="km">-3636.8443109069399</X>
                        <Y units="km">5164.1867593687002</Y>
                        <Z units="km">2507.7616178387998</Z>
                        <X_DOT units="km/s">-2.9507873947932</X_DOT>
                        <Y_DOT units="km/s">-4.6706254213851901</Y_DOT>
                        <Z_DOT units="km/s">5.3091811764552199</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-288T15:58:39.498Z</EPOCH>
                        <X units="km">4300.5072842115696</X>
                        <Y units="km">137.93271311239499</Y>
                        <Z units="km">-5272.9034597013997</Z>
                        <X_DOT units="km/s">-1.4320719239995101</X_DOT>
                        <Y_DOT units="km/s">7.4472362900455096</Y_DOT>
                        <Z_DOT units="km/s">-0.97580119910935004</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-288T16:58:39.498Z</EPOCH>
                        <X units="km">-1622.2296020725501</X>
                        <Y units="km">-5325.6487846673499</Y>
                        <Z units="km">3889.5526955997698</Z>
                        <X_DOT units="km/s">4.6964878175440097</X_DOT>
                        <Y_DOT units="km/s">-4.4459721525821898</Y_DOT>
                        <Z_DOT units="km/s">-4.1149523369599201</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-288T17:58:39.498Z</EPOCH>
                        <X units="km">-2279.4003544254201</X>
                        <Y units="km">6386.4278196661999</Y>
                        <Z units="km">502.60456338771797</Z>
                        <X_DOT units="km/s">-4.3229069716123503</X_DOT>
                        <Y_DOT units="km/s">-2.02496548068217</Y_DOT>
                        <Z_DOT units="km/s">5.9899958034613698</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-288T18:58:39.498Z</EPOCH>
                        <X units="km">4433.67156363513</X>
                        <Y units="km">-2464.21177510388</Y>
                        <Z units="km">-4535.69685595395</Z>
                        <X_DOT units="km/s">0.60664977091394001</X_DOT>
                        <Y_DOT units="km/s">6.9309642322156</Y_DOT>
                        <Z_DOT units="km/s">-3.1785268707138399</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-288T19:58:39.498Z</EPOCH>
                        <X units="km">-3137.6046446288101</X>
                        <Y units="km">-3363.9498351410102</Y>
                        <Z units="km">4993.5167629350399</Z>
                        <X_DOT units="km/s">3.55998253596379</X_DOT>
                        <Y_DOT units="km/s">-6.4534709853587504</Y_DOT>
                        <Z_DOT units="km/s">-2.1054911117601098</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-288T20:58:39.498Z</EPOCH>
                        <X units="km">-555.12394129083896</X>
                        <Y units="km">6593.0251302796796</Y>
                        <Z units="km">-1580.9190431064101</Z>
                        <X_DOT units="km/s">-4.9677890216337497</X_DOT>
                        <Y_DOT units="km/s">0.95182440065672003</Y_DOT>
                        <Z_DOT units="km/s">5.7465788978001804</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-288T21:58:39.498Z</EPOCH>
                        <X units="km">3835.36684978013</X>
                        <Y units="km">-4684.3864134057703</Y>
                        <Z units="km">-3102.63874869847</Z>
                        <X_DOT units="km/s">2.5327789424412601</X_DOT>
                        <Y_DOT units="km/s">5.3082161810223303</Y_DOT>
                        <Z_DOT units="km/s">-4.8973820236557302</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-288T22:58:39.498Z</EPOCH>
                        <X units="km">-4120.8955660310703</X>
                        <Y units="km">-856.87059982151095</Y>
                        <Z units="km">5326.5355704574704</Z>
                        <X_DOT units="km/s">1.84338941562349</X_DOT>
                        <Y_DOT units="km/s">-7.4365377929211602</Y_DOT>
                        <Z_DOT units="km/s">0.22785149389025999</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-288T23:58:39.498Z</EPOCH>
                        <X units="km">1247.1033781051699</X>
                        <Y units="km">5748.8786714705502</Y>
                        <Z units="km">-3420.58795530611</Z>
                        <X_DOT units="km/s">-4.7852430189502098</X_DOT>
                        <Y_DOT units="km/s">3.7812430547295302</Y_DOT>
                        <Z_DOT units="km/s">4.6196203263117601</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-289T00:58:39.498Z</EPOCH>
                        <X units="km">2607.9331884069502</X>
                        <Y units="km">-6166.3058798968896</Y>
                        <Z units="km">-1191.96838542313</Z>
                        <X_DOT units="km/s">4.0297429458263299</X_DOT>
                        <Y_DOT units="km/s">2.8286745757094902</Y_DOT>
                        <Z_DOT units="km/s">-5.8659850829809796</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-289T01:58:39.498Z</EPOCH>
                        <X units="km">-4413.4286435505901</X>
                        <Y units="km">1797.1261517528901</Y>
                        <Z units="km">4837.5149424408701</Z>
                        <X_DOT units="km/s">-0.16610768635032999</X_DOT>
                        <Y_DOT units="km/s">-7.2340021723898804</Y_DOT>
                        <Z_DOT units="km/s">2.5266322870994999</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-289T02:58:39.498Z</EPOCH>
                        <X units="km">2830.1286786898099</X>
                        <Y units="km">3985.8387841625899</Y>
                        <Z units="km">-4735.1524839453596</Z>
                        <X_DOT units="km/s">-3.81435209488092</X_DOT>
                        <Y_DOT units="km/s">6.0144937039285598</Y_DOT>
                        <Z_DOT units="km/s">2.78550904391229</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-289T04:00:30.000Z</EPOCH>
                        <X units="km">1484.3635415051699</X>
                        <Y units="km">-6629.7721084097402</Y>
                        <Z units="km">241.94155694878299</Z>
                        <X_DOT units="km/s">4.6774292445760599</X_DOT>
                        <Y_DOT units="km/s">0.81786777341907002</Y_DOT>
                        <Z_DOT units="km/s">-6.0121187868884798</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-289T05:00:30.000Z</EPOCH>
                        <X units="km">-4174.9984481778001</X>
                        <Y units="km">3492.86329810086</Y>
                        <Z units="km">4062.5812268312998</Z>
                        <X_DOT units="km/s">-1.5600815759856499</X_DOT>
                        <Y_DOT units="km/s">-6.4131495632814701</Y_DOT>
                        <Z_DOT units="km/s">3.8952553136277701</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-289T06:00:30.000Z</EPOCH>
                        <X units="km">3658.3423973945701</X>
                        <Y units="km">2376.0889229690101</Y>
                        <Z units="km">-5224.1406799467304</Z>
                        <X_DOT units="km/s">-2.7529528854717098</X_DOT>
                        <Y_DOT units="km/s">7.0200522721140901</Y_DOT>
                        <Z_DOT units="km/s">1.26534327495414</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-289T07:00:30.000Z</EPOCH>
                        <X units="km">-297.35313546633</X>
                        <Y units="km">-6395.4516050205903</Y>
                        <Z units="km">2275.2634556897201</Z>
                        <X_DOT units="km/s">4.9372446060369102</X_DOT>
                        <Y_DOT units="km/s">-2.1764773504283399</Y_DOT>
                        <Z_DOT units="km/s">-5.4426970628749798</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-289T08:00:30.000Z</EPOCH>
                        <X units="km">-3261.0193727470801</X>
                        <Y units="km">5449.12502764905</Y>
                        <Z units="km">2420.05655653643</Z>
                        <X_DOT units="km/s">-3.2990195675476999</X_DOT>
                        <Y_DOT units="km/s">-4.3686355155943204</Y_DOT>
                        <Z_DOT units="km/s">5.3613191758982399</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-289T09:00:30.000Z</EPOCH>
                        <X units="km">4316.1517631630104</X>
                        <Y units="km">-249.28552684149301</Y>
                        <Z units="km">-5255.8349266117502</Z>
                        <X_DOT units="km/s">-0.88504180046322001</X_DOT>
                        <Y_DOT units="km/s">7.5169789815945096</Y_DOT>
                        <Z_DOT units="km/s">-1.0856616987793499</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-289T10:00:30.000Z</EPOCH>
                        <X units="km">-2016.7113446902599</X>
                        <Y units="km">-5138.3488839236497</Y>
                        <Z units="km">3956.60933712224</Z>
                        <X_DOT units="km/s">4.3745605807630703</X_DOT>
                        <Y_DOT units="km/s">-4.8324600224184202</Y_DOT>
                        <Z_DOT units="km/s">-4.0325736756050103</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-289T11:00:30.000Z</EPOCH>
                        <X units="km">-1811.3167896033499</X>
                        <Y units="km">6541.5698790181996</Y>
                        <Z units="km">403.740082729981</Z>
                        <X_DOT units="km/s">-4.4776037892896303</X_DOT>
                        <Y_DOT units="km/s">-1.6203040453890301</Y_DOT>
                        <Z_DOT units="km/s">5.9993647163121304</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-289T12:00:30.000Z</EPOCH>
                        <X units="km">4257.1087215464504</X>
                        <Y units="km">-2843.9095161221599</Y>
                        <Z units="km">-4482.3394154424004</Z>
                        <X_DOT units="km/s">1.11846774501118</X_DOT>
                        <Y_DOT units="km/s">6.8226150831930497</Y_DOT>
                        <Z_DOT units="km/s">-3.2728343633833901</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-289T13:00:30.000Z</EPOCH>
                        <X units="km">-3389.5393166652402</X>
                        <Y units="km">-3054.4865816271599</Y>
                        <Z units="km">5027.4180333294898</Z>
                        <X_DOT units="km/s">3.0877490945530299</X_DOT>
                        <Y_DOT units="km/s">-6.7249234534128899</Y_DOT>
                        <Z_DOT units="km/s">-1.9995223814222201</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-289T14:00:30.000Z</EPOCH>
                        <X units="km">-69.728654908141706</X>
                        <Y units="km">6593.0548943997301</Y>
                        <Z units="km">-1675.7120207719699</Z>
                        <X_DOT units="km/s">-4.9023023942369504</X_DOT>
                        <Y_DOT units="km/s">1.3923987077843201</Y_DOT>
                        <Z_DOT units="km/s">5.7120996844645999</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-289T15:00:30.000Z</EPOCH>
                        <X units="km">3493.5561692002502</X>
                        <Y units="km">-4994.3387285348899</Y>
                        <Z units="km">-3020.8194582850001</Z>
                        <X_DOT units="km/s">2.9267953088757102</X_DOT>
                        <Y_DOT units="km/s">5.0396485905777197</Y_DOT>
                        <Z_DOT units="km/s">-4.9620624996512799</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-289T16:00:30.000Z</EPOCH>
                        <X units="km">-4187.8440318118801</X>
                        <Y units="km">-477.29387315550701</Y>
                        <Z units="km">5322.1079443290801</Z>
                        <X_DOT units="km/s">1.2966737372244199</X_DOT>
                        <Y_DOT units="km/s">-7.5465586393946102</Y_DOT>
                        <Z_DOT units="km/s">0.34075078227089001</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-289T17:00:30.000Z</EPOCH>
                        <X units="km">1670.64033068548</X>
                        <Y units="km">5593.9664812614901</Y>
                        <Z units="km">-3496.20220718375</Z>
                        <X_DOT units="km/s">-4.51056620334389</X_DOT>
                        <Y_DOT units="km/s">4.1843357082905204</Y_DOT>
                        <Z_DOT units="km/s">4.5474466660128297</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-289T18:00:30.000Z</EPOCH>
                        <X units="km">2156.2428755608998</X>
                        <Y units="km">-6355.2691394950798</Y>
                        <Z units="km">-1094.91658473709</Z>
                        <X_DOT units="km/s">4.2408802799104501</X_DOT>
                        <Y_DOT units="km/s">2.44451356025266</Y_DOT>
                        <Z_DOT units="km/s">-5.8906681333179103</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-289T19:00:30.000Z</EPOCH>
                        <X units="km">-4284.4074491297297</X>
                        <Y units="km">2181.97479895786</Y>
                        <Z units="km">4795.5169745125904</Z>
                        <X_DOT units="km/s">-0.69737929411181998</X_DOT>
                        <Y_DOT units="km/s">-7.1657792480140996</Y_DOT>
                        <Z_DOT units="km/s">2.6274168039694699</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-289T20:00:30.000Z</EPOCH>
                        <X units="km">3123.9340453262498</X>
                        <Y units="km">3702.9296487370302</Y>
                        <Z units="km">-4780.0397757874198</Z>
                        <X_DOT units="km/s">-3.3755276654210999</X_DOT>
                        <Y_DOT units="km/s">6.3138284326240397</Y_DOT>
                        <Z_DOT units="km/s">2.6870716218528599</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-289T21:00:30.000Z</EPOCH>
                        <X units="km">468.74953270011702</X>
                        <Y units="km">-6706.3635221894101</Y>
                        <Z units="km">999.61404875527603</Z>
                        <X_DOT units="km/s">4.8434395003889499</X_DOT>
                        <Y_DOT units="km/s">-0.55280661061615999</Y_DOT>
                        <Z_DOT units="km/s">-5.9119748991420504</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-289T22:00:30.000Z</EPOCH>
                        <X units="km">-3666.8819642439298</X>
                        <Y units="km">4500.6543622860499</Y>
                        <Z units="km">3528.6246225140899</Z>
                        <X_DOT units="km/s">-2.56423861285763</X_DOT>
                        <Y_DOT units="km/s">-5.64044364797049</Y_DOT>
                        <Z_DOT units="km/s">4.5097322356073697</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-289T23:00:30.000Z</EPOCH>
                        <X units="km">4051.3173222939399</X>
                        <Y units="km">1220.2461837487799</Y>
                        <Z units="km">-5330.9637470555899</Z>
                        <X_DOT units="km/s">-1.69064046758852</X_DOT>
                        <Y_DOT units="km/s">7.4447144262809797</Y_DOT>
                        <Z_DOT units="km/s">0.41818794012900001</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-290T00:00:30.000Z</EPOCH>
                        <X units="km">-1286.98369997128</X>
                        <Y units="km">-5987.5102673352303</Y>
                        <Z units="km">2939.7289701446998</Z>
                        <X_DOT units="km/s">4.6357016606439796</X_DOT>
                        <Y_DOT units="km/s">-3.47188989276377</Y_DOT>
                        <Z_DOT units="km/s">-5.0201927197703</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-290T01:00:30.000Z</EPOCH>
                        <X units="km">-2441.8029409583201</X>
                        <Y units="km">6106.8818613717303</Y>
                        <Z units="km">1717.08669955953</Z>
                        <X_DOT units="km/s">-3.9931470501930302</X_DOT>
                        <Y_DOT units="km/s">-3.21017285037273</Y_DOT>
                        <Z_DOT units="km/s">5.6959968567990904</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-290T02:01:00.000Z</EPOCH>
                        <X units="km">4308.5177144054396</X>
                        <Y units="km">-1240.51916245289</Y>
                        <Z units="km">-5119.6472670713802</Z>
                        <X_DOT units="km/s">0.1024044189146</X_DOT>
                        <Y_DOT units="km/s">7.4497238959404202</Y_DOT>
                        <Z_DOT units="km/s">-1.7223034788979601</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-290T03:01:00.000Z</EPOCH>
                        <X units="km">-2707.0718969095901</X>
                        <Y units="km">-4482.7103004501696</Y>
                        <Z units="km">4323.2560525771196</Z>
                        <X_DOT units="km/s">3.7605104401651901</X_DOT>
                        <Y_DOT units="km/s">-5.6763323970459902</Y_DOT>
                        <Z_DOT units="km/s">-3.5202880520075901</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-290T04:01:00.000Z</EPOCH>
                        <X units="km">-957.89649214429801</X>
                        <Y units="km">6730.4367294609001</Y>
                        <Z units="km">-179.28808360265299</Z>
                        <X_DOT units="km/s">-4.7137029175195204</X_DOT>
                        <Y_DOT units="km/s">-0.52005184492727996</Y_DOT>
                        <Z_DOT units="km/s">6.0134572410853702</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-290T05:01:00.000Z</EPOCH>
                        <X units="km">3902.6808303127</X>
                        <Y units="km">-3732.4597121279198</Y>
                        <Z units="km">-4139.2380127319002</Z>
                        <X_DOT units="km/s">2.02166938646715</X_DOT>
                        <Y_DOT units="km/s">6.3229124849653999</Y_DOT>
                        <Z_DOT units="km/s">-3.8030271821325599</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-290T06:01:00.000Z</EPOCH>
                        <X units="km">-3806.1579699856802</X>
                        <Y units="km">-2158.0671951517302</Y>
                        <Z units="km">5191.0485065319499</Z>
                        <X_DOT units="km/s">2.21715979872836</X_DOT>
                        <Y_DOT units="km/s">-7.2085890263247201</Y_DOT>
                        <Z_DOT units="km/s">-1.3684588856789</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-290T07:01:00.000Z</EPOCH>
                        <X units="km">794.98701881248405</X>
                        <Y units="km">6382.5081361747698</Y>
                        <Z units="km">-2217.4277761154799</Z>
                        <X_DOT units="km/s">-4.7388936389100902</X_DOT>
                        <Y_DOT units="km/s">2.4849102285580198</Y_DOT>
                        <Z_DOT units="km/s">5.4730433049518599</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-290T08:01:00.000Z</EPOCH>
                        <X units="km">2851.4363638713498</X>
                        <Y units="km">-5636.2743252886203</Y>
                        <Z units="km">-2523.6086078715002</Z>
                        <X_DOT units="km/s">3.5987775272506699</X_DOT>
                        <Y_DOT units="km/s">4.1868535628746297</Y_DOT>
                        <Z_DOT units="km/s">-5.30324625061247</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-290T09:01:00.000Z</EPOCH>
                        <X units="km">-4264.6687770509297</X>
                        <Y units="km">514.61380562833995</Y>
                        <Z units="km">5257.7588318602002</Z>
                        <X_DOT units="km/s">0.31293443304488</X_DOT>
                        <Y_DOT units="km/s">-7.5935015865255897</Y_DOT>
                        <Z_DOT units="km/s">0.99268863741568003</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-290T10:01:00.000Z</EPOCH>
                        <X units="km">2407.4375782615898</X>
                        <Y units="km">5019.1669241160998</Y>
                        <Z units="km">-3914.24807038163</Z>
                        <X_DOT units="km/s">-3.9764825373453898</X_DOT>
                        <Y_DOT units="km/s">5.0947055850229699</Y_DOT>
                        <Z_DOT units="km/s">4.0927188420031104</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-290T11:01:00.000Z</EPOCH>
                        <X units="km">1330.1008064084999</X>
                        <Y units="km">-6647.40460087048</Y>
                        <Z units="km">-519.58788510321199</Z>
                        <X_DOT units="km/s">4.5726771131908297</X_DOT>
                        <Y_DOT units="km/s">1.3739526372808699</Y_DOT>
                        <Z_DOT units="km/s">-5.9899269551173804</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-290T12:01:00.000Z</EPOCH>
                        <X units="km">-4008.9291806174101</X>
                        <Y units="km">3112.4734822055598</Y>
                        <Z units="km">4512.8674544748001</Z>
                        <X_DOT units="km/s">-1.6362143921267001</X_DOT>
                        <Y_DOT units="km/s">-6.7679111382389401</Y_DOT>
                        <Z_DOT units="km/s">3.2018752539286299</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-290T13:01:00.000Z</EPOCH>
                        <X units="km">3612.9060624102799</X>
                        <Y units="km">2855.9665465637399</Y>
                        <Z units="km">-5011.1883774628895</Z>
                        <X_DOT units="km/s">-2.5579161278313398</X_DOT>
                        <Y_DOT units="km/s">6.8970219504093704</Y_DOT>
                        <Z_DOT units="km/s">2.08709956448594</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-290T14:01:00.000Z</EPOCH>
                        <X units="km">-406.83736596628103</X>
                        <Y units="km">-6600.1917090173301</Y>
                        <Z units="km">1565.04189405173</Z>
                        <X_DOT units="km/s">4.7793027830964201</X_DOT>
                        <Y_DOT units="km/s">-1.6689910110312001</Y_DOT>
                        <Z_DOT units="km/s">-5.7537108912840802</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-290T15:01:00.000Z</EPOCH>
                        <X units="km">-3083.96455516695</X>
                        <Y units="km">5217.6585554312696</Y>
                        <Z units="km">3072.0561142985898</Z>
                        <X_DOT units="km/s">-3.3023995155844901</X_DOT>
                        <Y_DOT units="km/s">-4.8609858881042403</Y_DOT>
                        <Z_DOT units="km/s">4.9170840796637796</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-290T16:01:00.000Z</EPOCH>
                        <X units="km">4212.6041789971696</X>
                        <Y units="km">237.11036152885899</Y>
                        <Z units="km">-5339.8486065997404</Z>
                        <X_DOT units="km/s">-0.72350313704688995</X_DOT>
                        <Y_DOT units="km/s">7.6081193638189504</Y_DOT>
                        <Z_DOT units="km/s">-0.23516372559995</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-290T17:01:00.000Z</EPOCH>
                        <X units="km">-2067.2259798668001</X>
                        <Y units="km">-5499.9219995782796</Y>
                        <Z units="km">3407.4684892321802</Z>
                        <X_DOT units="km/s">4.1855040501944298</X_DOT>
                        <Y_DOT units="km/s">-4.4512120831269897</Y_DOT>
                        <Z_DOT units="km/s">-4.6285516212492004</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-290T18:01:00.000Z</EPOCH>
                        <X units="km">-1648.3365993817399</X>
                        <Y units="km">6493.5135358670204</Y>
                        <Z units="km">1157.76658593959</Z>
                        <X_DOT units="km/s">-4.4094242064185201</X_DOT>
                        <Y_DOT units="km/s">-2.17735418742219</Y_DOT>
                        <Z_DOT units="km/s">5.8732171592255398</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-290T19:01:00.000Z</EPOCH>
                        <X units="km">4111.3224939031497</X>
                        <Y units="km">-2423.4940258174001</Y>
                        <Z units="km">-4850.5730557373399</Z>
                        <X_DOT units="km/s">1.2244236477526</X_DOT>
                        <Y_DOT units="km/s">7.1157515588887899</Y_DOT>
                        <Z_DOT units="km/s">-2.52242708916839</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-290T20:01:00.000Z</EPOCH>
                        <X units="km">-3375.5393142038902</X>
                        <Y units="km">-3520.7669722967198</Y>
                        <Z units="km">4723.50938745031</Z>
                        <X_DOT units="km/s">2.8945815467929701</X_DOT>
                        <Y_DOT units="km/s">-6.5267035448518103</Y_DOT>
                        <Z_DOT units="km/s">-2.78918094914409</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-290T21:01:00.000Z</EPOCH>
                        <X units="km">58.198539026186701</X>
                        <Y units="km">6736.98464437434</Y>
                        <Z units="km">-935.92464631971802</Z>
                        <X_DOT units="km/s">-4.7754363285211303</X_DOT>
                        <Y_DOT units="km/s">0.85577146407019</Y_DOT>
                        <Z_DOT units="km/s">5.9235086617054202</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-290T22:01:00.000Z</EPOCH>
                        <X units="km">3327.16243827686</X>
                        <Y units="km">-4703.5821847029301</Y>
                        <Z units="km">-3618.0377813381501</Z>
                        <X_DOT units="km/s">2.9646145100658501</X_DOT>
                        <Y_DOT units="km/s">5.4935380128075098</Y_DOT>
                        <Z_DOT units="km/s">-4.42615644978655</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-290T23:01:00.000Z</EPOCH>
                        <X units="km">-4114.7630880605402</X>
                        <Y units="km">-977.55813886864701</Y>
                        <Z units="km">5310.6359482486396</Z>
                        <X_DOT units="km/s">1.1248529899458799</X_DOT>
                        <Y_DOT units="km/s">-7.5639644812220803</Y_DOT>
                        <Z_DOT units="km/s">-0.52095431502999001</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-291T00:01:00.000Z</EPOCH>
                        <X units="km">1749.24502831974</X>
                        <Y units="km">5908.9233974999497</Y>
                        <Z units="km">-2885.0738216810601</Z>
                        <X_DOT units="km/s">-4.3429283956906897</X_DOT>
                        <Y_DOT units="km/s">3.7511932228106799</Y_DOT>
                        <Z_DOT units="km/s">5.0620819556843504</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-291T01:01:00.000Z</EPOCH>
                        <X units="km">1990.6378145078299</X>
                        <Y units="km">-6240.6145720612503</Y>
                        <Z units="km">-1828.8542877376799</Z>
                        <X_DOT units="km/s">4.20936179835501</X_DOT>
                        <Y_DOT units="km/s">2.9911145845151301</Y_DOT>
                        <Z_DOT units="km/s">-5.6540297743953696</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-291T02:01:00.000Z</EPOCH>
                        <X units="km">-4163.1005270706801</X>
                        <Y units="km">1725.86339385016</Y>
                        <Z units="km">5078.7473988812299</Z>
                        <X_DOT units="km/s">-0.82773452532812997</X_DOT>
                        <Y_DOT units="km/s">-7.3968840369227102</Y_DOT>
                        <Z_DOT units="km/s">1.8279694708929699</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-291T03:01:00.000Z</EPOCH>
                        <X units="km">3143.7815075876301</X>
                        <Y units="km">4140.9655122820895</Y>
                        <Z units="km">-4391.2918688550999</Z>
                        <X_DOT units="km/s">-3.1886137966124499</X_DOT>
                        <Y_DOT units="km/s">6.04960137652263</Y_DOT>
                        <Z_DOT units="km/s">3.42536932404309</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-291T04:01:00.000Z</EPOCH>
                        <X units="km">325.58686172529502</X>
                        <Y units="km">-6785.7571852001302</Y>
                        <Z units="km">241.76166220263801</Z>
                        <X_DOT units="km/s">4.7482235683829401</X_DOT>
                        <Y_DOT units="km/s">0.0041000293658799997</Y_DOT>
                        <Z_DOT units="km/s">-6.0127242500710301</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-291T05:01:00.000Z</EPOCH>
                        <X units="km">-3514.3307872527898</X>
                        <Y units="km">4156.6747336975404</Y>
                        <Z units="km">4063.3564976336202</Z>
                        <X_DOT units="km/s">-2.6358947449342298</X_DOT>
                        <Y_DOT units="km/s">-6.0509086498671101</Y_DOT>
                        <Z_DOT units="km/s">3.89466035638298</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-291T06:01:00.000Z</EPOCH>
                        <X units="km">4010.7521452495698</X>
                        <Y units="km">1715.56422536688</Y>
                        <Z units="km">-5223.8026367218399</Z>
                        <X_DOT units="km/s">-1.50951917355632</X_DOT>
                        <Y_DOT units="km/s">7.3878851585930896</Y_DOT>
                        <Z_DOT units="km/s">1.26703122413547</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-291T07:01:00.000Z</EPOCH>
                        <X units="km">-1388.81379087604</X>
                        <Y units="km">-6250.0096361260103</Y>
                        <Z units="km">2274.3973992425999</Z>
                        <X_DOT units="km/s">4.4910375696032396</X_DOT>
                        <Y_DOT units="km/s">-2.9894053472321001</Y_DOT>
                        <Z_DOT units="km/s">-5.4436499078775897</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-291T08:01:00.000Z</EPOCH>
                        <X units="km">-2279.4224716916001</X>
                        <Y units="km">5926.7787809042902</Y>
                        <Z units="km">2421.8716320171902</Z>
                        <X_DOT units="km/s">-3.9980831715385698</X_DOT>
                        <Y_DOT units="km/s">-3.7401512115005699</Y_DOT>
                        <Z_DOT units="km/s">5.3603100934865298</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-291T09:01:00.000Z</EPOCH>
                        <X units="km">4209.2352298412397</X>
                        <Y units="km">-982.88844265800799</Y>
                        <Z units="km">-5256.1537221201897</Z>
                        <X_DOT units="km/s">0.41539567824811002</X_DOT>
                        <Y_DOT units="km/s">7.5581459990375102</Y_DOT>
                        <Z_DOT units="km/s">-1.08341812178874</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-291T10:01:00.000Z</EPOCH>
                        <X units="km">-2867.15021723067</X>
                        <Y units="km">-4717.5447858734897</Y>
                        <Z units="km">3955.70709300721</Z>
                        <X_DOT units="km/s">3.48186979147291</X_DOT>
                        <Y_DOT units="km/s">-5.5094754954095704</Y_DOT>
                        <Z_DOT units="km/s">-4.0341953432142201</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-291T11:01:00.000Z</EPOCH>
                        <X units="km">-664.28045853427398</X>
                        <Y units="km">6755.30938656533</Y>
                        <Z units="km">406.04681995094802</Z>
                        <X_DOT units="km/s">-4.6883561124593003</X_DOT>
                        <Y_DOT units="km/s">-0.83138020388453004</Y_DOT>
                        <Z_DOT units="km/s">5.9990570171327597</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-291T12:01:00.000Z</EPOCH>
                        <X units="km">3706.8067190952302</X>
                        <Y units="km">-3528.76167581152</Y>
                        <Z units="km">-4483.7585336251204</Z>
                        <X_DOT units="km/s">2.26992521982997</X_DOT>
                        <Y_DOT units="km/s">6.5319479701738397</Y_DOT>
                        <Z_DOT units="km/s">-3.2707664984646998</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-291T13:01:00.000Z</EPOCH>
                        <X units="km">-3862.1893785544598</X>
                        <Y units="km">-2430.40955699607</Y>
                        <Z units="km">5027.0131966250201</Z>
                        <X_DOT units="km/s">1.8904550675901599</X_DOT>
                        <Y_DOT units="km/s">-7.1535604315189101</Y_DOT>
                        <Z_DOT units="km/s">-2.0021512029383</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-291T14:01:00.000Z</EPOCH>
                        <X units="km">1059.1876359943401</X>
                        <Y units="km">6508.7658086660103</Y>
                        <Z units="km">-1672.4089591541799</Z>
                        <X_DOT units="km/s">-4.5911825213253303</X_DOT>
                        <Y_DOT units="km/s">2.20789273445076</Y_DOT>
                        <Z_DOT units="km/s">5.7134344404361697</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-291T15:01:00.000Z</EPOCH>
                        <X units="km">2587.0654363435501</X>
                        <Y units="km">-5516.6388568946504</Y>
                        <Z units="km">-3023.5658874841401</Z>
                        <X_DOT units="km/s">3.7457569492156702</X_DOT>
                        <Y_DOT units="km/s">4.4672328496473597</Y_DOT>
                        <Z_DOT units="km/s">-4.9604256054600198</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-291T16:01:00.000Z</EPOCH>
                        <X units="km">-4207.4742855923596</X>
                        <Y units="km">243.74276437934799</Y>
                        <Z units="km">5322.6583227802503</Z>
                        <X_DOT units="km/s">-0.013538164394170001</X_DOT>
                        <Y_DOT units="km/s">-7.65708663894931</Y_DOT>
                        <Z_DOT units="km/s">0.33679484921559999</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-291T17:01:00.000Z</EPOCH>
                        <X units="km">2602.28678392038</X>
                        <Y units="km">5228.2248661481199</Y>
                        <Z units="km">-3492.91436322032</Z>
                        <X_DOT units="km/s">-3.7282987649386001</X_DOT>
                        <Y_DOT units="km/s">4.8912281275652898</Y_DOT>
                        <Z_DOT units="km/s">4.5506706714539202</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-291T18:01:00.000Z</EPOCH>
                        <X units="km">1037.3131995439601</X>
                        <Y units="km">-6629.5129944583296</Y>
                        <Z units="km">-1098.7129602601899</Z>
                        <X_DOT units="km/s">4.5963659928359499</X_DOT>
                        <Y_DOT units="km/s">1.6866802899425499</Y_DOT>
                        <Z_DOT units="km/s">-5.8901392393311296</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-291T19:01:00.000Z</EPOCH>
                        <X units="km">-3848.0108529567001</X>
                        <Y units="km">2879.7160766376401</Y>
                        <Z units="km">4797.5653076028102</Z>
                        <X_DOT units="km/s">-1.91236455884894</X_DOT>
                        <Y_DOT units="km/s">-6.9423857979934001</Y_DOT>
                        <Z_DOT units="km/s">2.6230992437482201</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-291T20:01:00.000Z</EPOCH>
                        <X units="km">3710.5589931108102</X>
                        <Y units="km">3117.9546357935001</Y>
                        <Z units="km">-4777.9206203977301</Z>
                        <X_DOT units="km/s">-2.2463262606257102</X_DOT>
                        <Y_DOT units="km/s">6.7961024644795298</Y_DOT>
                        <Z_DOT units="km/s">2.69204189455998</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-291T21:01:00.000Z</EPOCH>
                        <X units="km">-684.55521268084999</X>
                        <Y units="km">-6688.21384258537</Y>
                        <Z units="km">994.93129214904297</Z>
                        <X_DOT units="km/s">4.6775612541749698</X_DOT>
                        <Y_DOT units="km/s">-1.36840851108464</Y_DOT>
                        <Z_DOT units="km/s">-5.9133987357956102</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-291T22:01:00.000Z</EPOCH>
                        <X units="km">-2843.8045605304701</X>
                        <Y units="km">5058.5423385754702</Y>
                        <Z units="km">3532.8308446993001</Z>
                        <X_DOT units="km/s">-3.4900872640072902</X_DOT>
                        <Y_DOT units="km/s">-5.1224862018471802</Y_DOT>
                        <Z_DOT units="km/s">4.5056867725175804</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-291T23:01:00.000Z</EPOCH>
                        <X units="km">4199.9701337359302</X>
                        <Y units="km">514.48150586822703</Y>
                        <Z units="km">-5330.5432650173598</Z>
                        <X_DOT units="km/s">-0.39358852938798999</X_DOT>
                        <Y_DOT units="km/s">7.6239345562563301</Y_DOT>
                        <Z_DOT units="km/s">0.42431463463520003</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-292T00:01:00.000Z</EPOCH>
                        <X units="km">-2291.31882365</X>
                        <Y units="km">-5681.4341083672698</Y>
                        <Z units="km">2935.59681090086</Z>
                        <X_DOT units="km/s">3.9739834932204698</X_DOT>
                        <Y_DOT units="km/s">-4.2093206048861402</Y_DOT>
                        <Z_DOT units="km/s">-5.0237076367804496</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-292T01:01:00.000Z</EPOCH>
                        <X units="km">-1362.6654070658101</X>
                        <Y units="km">6432.9394941191704</Y>
                        <Z units="km">1722.86218986062</Z>
                        <X_DOT units="km/s">-4.4824080544240896</X_DOT>
                        <Y_DOT units="km/s">-2.4856614489234299</Y_DOT>
                        <Z_DOT units="km/s">5.6938775797956902</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-292T02:01:00.000Z</EPOCH>
                        <X units="km">3989.4424533809201</X>
                        <Y units="km">-2171.78572443851</Y>
                        <Z units="km">-5067.0440933534101</Z>
                        <X_DOT units="km/s">1.52504715907841</X_DOT>
                        <Y_DOT units="km/s">7.2465907257048503</Y_DOT>
                        <Z_DOT units="km/s">-1.90912940429804</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-292T03:01:00.000Z</EPOCH>
                        <X units="km">-3512.93056697068</X>
                        <Y units="km">-3768.9371782317999</Y>
                        <Z units="km">4423.23134990575</Z>
                        <X_DOT units="km/s">2.6031991589681698</X_DOT>
                        <Y_DOT units="km/s">-6.3793651108959999</Y_DOT>
                        <Z_DOT units="km/s">-3.3588633504582899</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-292T04:01:00.000Z</EPOCH>
                        <X units="km">346.91879391344298</X>
                        <Y units="km">6783.04185541889</Y>
                        <Z units="km">-352.62044222575997</Z>
                        <X_DOT units="km/s">-4.7224171891209501</X_DOT>
                        <Y_DOT units="km/s">0.54476208723361996</Y_DOT>
                        <Z_DOT units="km/s">6.0037441792619397</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-292T05:01:00.000Z</EPOCH>
                        <X units="km">3114.1146747176099</X>
                        <Y units="km">-4513.3474816071903</Y>
                        <Z units="km">-4027.4196098667098</Z>
                        <X_DOT units="km/s">3.1911435905010901</X_DOT>
                        <Y_DOT units="km/s">5.7214928972181802</Y_DOT>
                        <Z_DOT units="km/s">-3.9525483543472699</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-292T06:01:00.000Z</EPOCH>
                        <X units="km">-4144.8540208555596</X>
                        <Y units="km">-1256.92438719805</Y>
                        <Z units="km">5228.0209982715896</Z>
                        <X_DOT units="km/s">0.79681314401556003</X_DOT>
                        <Y_DOT units="km/s">-7.5318099860652197</Y_DOT>
                        <Z_DOT units="km/s">-1.17738840344859</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-292T07:01:00.000Z</EPOCH>
                        <X units="km">1998.26004254094</X>
                        <Y units="km">6055.0784293298602</Y>
                        <Z units="km">-2373.0486680230401</Z>
                        <X_DOT units="km/s">-4.1719379171858</X_DOT>
                        <Y_DOT units="km/s">3.4824670692419302</Y_DOT>
                        <Z_DOT units="km/s">5.3895323606891798</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-292T08:01:00.000Z</EPOCH>
                        <X units="km">1719.0259272337501</X>
                        <Y units="km">-6139.0068254452099</Y>
                        <Z units="km">-2370.0170232618898</Z>
                        <X_DOT units="km/s">4.3283736253069804</X_DOT>
                        <Y_DOT units="km/s">3.2862647040033601</Y_DOT>
                        <Z_DOT units="km/s">-5.3928148807008496</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-292T09:01:00.000Z</EPOCH>
                        <X units="km">-4082.5822719537</X>
                        <Y units="km">1454.0307123130101</Y>
                        <Z units="km">5226.7421629385999</Z>
                        <X_DOT units="km/s">-1.14331157190366</X_DOT>
                        <Y_DOT units="km/s">-7.4853809194877901</Y_DOT>
                        <Z_DOT units="km/s">1.1840752949448199</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-292T10:01:00.000Z</EPOCH>
                        <X units="km">3317.8904512162298</X>
                        <Y units="km">4366.7513803279699</Y>
                        <Z units="km">-4029.16966031018</Z>
                        <X_DOT units="km/s">-2.9252188757651898</X_DOT>
                        <Y_DOT units="km/s">5.8619757014462204</Y_DOT>
                        <Z_DOT units="km/s">3.9487881586970999</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-292T11:01:00.000Z</EPOCH>
                        <X units="km">34.484719307665998</X>
                        <Y units="km">-6789.4359765712197</Y>
                        <Z units="km">-347.94198685952898</Z>
                        <X_DOT units="km/s">4.74434804276438</X_DOT>
                        <Y_DOT units="km/s">0.32287583794065999</Y_DOT>
                        <Z_DOT units="km/s">-6.00612764648353</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-292T12:01:00.000Z</EPOCH>
                        <X units="km">-3334.5511175306501</X>
                        <Y units="km">3934.6748334415602</Y>
                        <Z units="km">4419.2702269708898</Z>
                        <X_DOT units="km/s">-2.89500126824713</X_DOT>
                        <Y_DOT units="km/s">-6.2472613727934103</Y_DOT>
                        <Z_DOT units="km/s">3.3644148379673098</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-292T13:01:00.000Z</EPOCH>
                        <X units="km">4084.8016495571201</X>
                        <Y units="km">1987.41769063736</Y>
                        <Z units="km">-5067.9315897317201</Z>
                        <X_DOT units="km/s">-1.1911929770737799</X_DOT>
                        <Y_DOT units="km/s">7.3086747792609197</Y_DOT>
                        <Z_DOT units="km/s">1.9058826079648299</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-292T14:01:00.000Z</EPOCH>
                        <X units="km">-1657.73840164486</X>
                        <Y units="km">-6358.9587257802496</Y>
                        <Z units="km">1728.0885132196699</Z>
                        <X_DOT units="km/s">4.3644169685721499</X_DOT>
                        <Y_DOT units="km/s">-2.69539019219348</Y_DOT>
                        <Z_DOT units="km/s">-5.6943258053459402</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-292T15:01:00.000Z</EPOCH>
                        <X units="km">-2026.46784135609</X>
                        <Y units="km">5786.2036917708601</Y>
                        <Z units="km">2931.2378037153999</Z>
                        <X_DOT units="km/s">-4.1619227368610101</X_DOT>
                        <Y_DOT units="km/s">-4.0161701465609303</Y_DOT>
                        <Z_DOT units="km/s">5.0255284256103403</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-292T16:01:00.000Z</EPOCH>
                        <X units="km">4171.7456831161699</X>
                        <Y units="km">-703.86972359148501</Y>
                        <Z units="km">-5330.40282716603</Z>
                        <X_DOT units="km/s">0.74110222945238002</X_DOT>
                        <Y_DOT units="km/s">7.5984825761563197</Y_DOT>
                        <Z_DOT units="km/s">-0.42599359847404</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-292T17:01:00.000Z</EPOCH>
                        <X units="km">-3073.35186693272</X>
                        <Y units="km">-4916.7990881133001</Y>
                        <Z units="km">3536.84355266081</Z>
                        <X_DOT units="km/s">3.2511280525400501</X_DOT>
                        <Y_DOT units="km/s">-5.28262055018069</Y_DOT>
                        <Z_DOT units="km/s">-4.5033233498624696</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-292T18:01:00.000Z</EPOCH>
                        <X units="km">-377.01446042730402</X>
                        <Y units="km">6715.8960405109601</Y>
                        <Z units="km">991.58977197860099</Z>
                        <X_DOT units="km/s">-4.73326342943143</X_DOT>
                        <Y_DOT units="km/s">-1.1488551501852999</Y_DOT>
                        <Z_DOT units="km/s">5.9117765815032799</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-292T19:01:00.000Z</EPOCH>
                        <X units="km">3564.3784591802901</X>
                        <Y units="km">-3282.60305267084</Y>
                        <Z units="km">-4777.0232173606801</Z>
                        <X_DOT units="km/s">2.55473323102989</X_DOT>
                        <Y_DOT units="km/s">6.6870593536173004</Y_DOT>
                        <Z_DOT units="km/s">-2.6943337446104501</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-292T20:01:00.000Z</EPOCH>
                        <X units="km">-3976.0378659558701</X>
                        <Y units="km">-2693.0316135161602</Y>
                        <Z units="km">4799.7420990661503</Z>
                        <X_DOT units="km/s">1.59085031742601</X_DOT>
                        <Y_DOT units="km/s">-7.0263915364446197</Y_DOT>
                        <Z_DOT units="km/s">-2.6183077447852598</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-292T21:01:00.000Z</EPOCH>
                        <X units="km">1339.77185830347</X>
                        <Y units="km">6577.4129385810502</Y>
                        <Z units="km">-1101.4498497014499</Z>
                        <X_DOT units="km/s">-4.5122998995998103</X_DOT>
                        <Y_DOT units="km/s">1.8968224007437899</Y_DOT>
                        <Z_DOT units="km/s">5.8871391386722696</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-292T22:01:00.000Z</EPOCH>
                        <X units="km">2361.57368126243</X>
                        <Y units="km">-5339.2695943258404</Y>
                        <Z units="km">-3491.9502784392498</Z>
                        <X_DOT units="km/s">3.9488127565373699</X_DOT>
                        <Y_DOT units="km/s">4.7166856012036904</Y_DOT>
                        <Z_DOT units="km/s">-4.5528421356772197</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-292T23:01:00.000Z</EPOCH>
                        <X units="km">-4214.0801430831798</X>
                        <Y units="km">-42.461298957224997</Y>
                        <Z units="km">5322.6986540797898</Z>
                        <X_DOT units="km/s">-0.339457478737</X_DOT>
                        <Y_DOT units="km/s">-7.65001283814426</Y_DOT>
                        <Z_DOT units="km/s">-0.33077841851563</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-293T00:01:00.000Z</EPOCH>
                        <X units="km">2836.8990311584598</X>
                        <Y units="km">5394.5730336412898</Y>
                        <Z units="km">-3025.09276845973</Z>
                        <X_DOT units="km/s">-3.53650962546266</X_DOT>
                        <Y_DOT units="km/s">4.6336500527200002</Y_DOT>
                        <Z_DOT units="km/s">4.95722843440526</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-293T01:01:00.000Z</EPOCH>
                        <X units="km">759.98997946851796</X>
                        <Y units="km">-6548.3039769922198</Y>
                        <Z units="km">-1669.7037728568</Z>
                        <X_DOT units="km/s">4.6893239303284702</X_DOT>
                        <Y_DOT units="km/s">1.9936913009397701</Y_DOT>
                        <Z_DOT units="km/s">-5.7165597182241603</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-293T02:01:00.000Z</EPOCH>
                        <X units="km">-3745.3837572924699</X>
                        <Y units="km">2612.62052066467</Y>
                        <Z units="km">5025.3361075601897</Z>
                        <X_DOT units="km/s">-2.2177899774938101</X_DOT>
                        <Y_DOT units="km/s">-7.0560617599486797</Y_DOT>
                        <Z_DOT units="km/s">2.0075248737892899</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-293T03:01:00.000Z</EPOCH>
                        <X units="km">3863.9143568354898</X>
                        <Y units="km">3357.82601372811</Y>
                        <Z units="km">-4484.3556617129998</Z>
                        <X_DOT units="km/s">-1.9690469311036101</X_DOT>
                        <Y_DOT units="km/s">6.6280473908814797</Y_DOT>
                        <Z_DOT units="km/s">3.2690107005378</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-293T04:01:00.000Z</EPOCH>
                        <X units="km">-972.71783439275202</X>
                        <Y units="km">-6714.9398857532697</Y>
                        <Z units="km">408.974808457444</Z>
                        <X_DOT units="km/s">4.6465972546673404</X_DOT>
                        <Y_DOT units="km/s">-1.0481412805643</Y_DOT>
                        <Z_DOT units="km/s">-6.0014450816513198</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-293T05:01:00.000Z</EPOCH>
                        <X units="km">-2647.2083617174899</X>
                        <Y units="km">4848.4988687377399</Y>
                        <Z units="km">3953.42492315041</Z>
                        <X_DOT units="km/s">-3.7295446364381002</X_DOT>
                        <Y_DOT units="km/s">-5.3407759374072103</Y_DOT>
                        <Z_DOT units="km/s">4.03630100133784</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-293T06:01:00.000Z</EPOCH>
                        <X units="km">4249.5038332274198</X>
                        <Y units="km">793.51056884654804</Y>
                        <Z units="km">-5256.1446097726102</Z>
                        <X_DOT units="km/s">-0.071946295771329993</X_DOT>
                        <Y_DOT units="km/s">7.56878841190992</Y_DOT>
                        <Z_DOT units="km/s">1.08371491969422</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-293T07:01:00.000Z</EPOCH>
                        <X units="km">-2547.3493669642999</X>
                        <Y units="km">-5813.2569450619103</Y>
                        <Z units="km">2424.03572423792</Z>
                        <X_DOT units="km/s">3.8240746356079902</X_DOT>
                        <Y_DOT units="km/s">-3.9219339513564999</Y_DOT>
                        <Z_DOT units="km/s">-5.3607380718525999</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-293T08:01:00.000Z</EPOCH>
                        <X units="km">-1102.13187568232</X>
                        <Y units="km">6309.9011223546004</Y>
                        <Z units="km">2272.73035315163</Z>
                        <X_DOT units="km/s">-4.62119704690957</X_DOT>
                        <Y_DOT units="km/s">-2.7788361601245799</Y_DOT>
                        <Z_DOT units="km/s">5.4425952524234704</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-293T09:01:00.000Z</EPOCH>
                        <X units="km">3929.4765198454302</X>
                        <Y units="km">-1892.6054024407799</Y>
                        <Z units="km">-5223.5246821011697</Z>
                        <X_DOT units="km/s">1.8432346172866401</X_DOT>
                        <Y_DOT units="km/s">7.3127111772314404</Y_DOT>
                        <Z_DOT units="km/s">-1.2662484232932001</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-293T10:01:00.000Z</EPOCH>
                        <X units="km">-3700.8334791857801</X>
                        <Y units="km">-3987.09471084186</Y>
                        <Z units="km">4065.1742450998599</Z>
                        <X_DOT units="km/s">2.35667656870026</X_DOT>
                        <Y_DOT units="km/s">-6.16818751600709</Y_DOT>
                        <Z_DOT units="km/s">-3.8929339296740499</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-293T11:01:00.000Z</EPOCH>
                        <X units="km">635.18263245400396</X>
                        <Y units="km">6766.5445022118201</Y>
                        <Z units="km">240.51988915559801</Z>
                        <X_DOT units="km/s">-4.7413745592967196</X_DOT>
                        <Y_DOT units="km/s">0.22190735714224</Y_DOT>
                        <Z_DOT units="km/s">6.01011206780524</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-293T12:01:00.000Z</EPOCH>
                        <X units="km">2952.9308621661398</X>
                        <Y units="km">-4276.1317020449997</Y>
                        <Z units="km">-4391.5163329554498</Z>
                        <X_DOT units="km/s">3.4609356118063701</X_DOT>
                        <Y_DOT units="km/s">5.90044165534926</Y_DOT>
                        <Z_DOT units="km/s">-3.42548844459168</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-293T13:01:00.000Z</EPOCH>
                        <X units="km">-4237.2569304756098</X>
                        <Y units="km">-1528.22802283177</Y>
                        <Z units="km">5079.73905348877</Z>
                        <X_DOT units="km/s">0.48782454592454999</X_DOT>
                        <Y_DOT units="km/s">-7.4287148025744596</Y_DOT>
                        <Z_DOT units="km/s">-1.8249923360723701</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-293T14:01:00.000Z</EPOCH>
                        <X units="km">2272.0978365384699</X>
                        <Y units="km">6146.7739990712298</Y>
                        <Z units="km">-1827.96704147623</Z>
                        <X_DOT units="km/s">-4.0676001619406899</X_DOT>
                        <Y_DOT units="km/s">3.1772981362508999</Y_DOT>
                        <Z_DOT units="km/s">5.6523862133787297</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-293T15:01:00.000Z</EPOCH>
                        <X units="km">1479.96064266135</X>
                        <Y units="km">-5978.3919250079898</Y>
                        <Z units="km">-2886.1891218298802</Z>
                        <X_DOT units="km/s">4.5100271507803296</X_DOT>
                        <Y_DOT units="km/s">3.5533004880956001</Y_DOT>
                        <Z_DOT units="km/s">-5.0633380197808702</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-293T16:01:00.000Z</EPOCH>
                        <X units="km">-4065.29849421479</X>
                        <Y units="km">1167.5596496743699</Y>
                        <Z units="km">5310.9514045161404</Z>
                        <X_DOT units="km/s">-1.46819921333434</X_DOT>
                        <Y_DOT units="km/s">-7.5041841158340201</Y_DOT>
                        <Z_DOT units="km/s">0.52195941674910995</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-293T17:01:00.000Z</EPOCH>
                        <X units="km">3535.9984469676601</X>
                        <Y units="km">4553.5752893266099</Y>
                        <Z units="km">-3615.15521712907</Z>
                        <X_DOT units="km/s">-2.7137687960966899</X_DOT>
                        <Y_DOT units="km/s">5.6177679485529604</Y_DOT>
                        <Z_DOT units="km/s">4.4276308069389101</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-293T18:01:00.000Z</EPOCH>
                        <X units="km">-246.35917989095199</X>
                        <Y units="km">-6729.6476881684403</Y>
                        <Z units="km">-937.37541375122601</Z>
                        <X_DOT units="km/s">4.8115373352216197</X_DOT>
                        <Y_DOT units="km/s">0.64061735842209</Y_DOT>
                        <Z_DOT units="km/s">-5.9255596164101298</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-293T19:01:00.000Z</EPOCH>
                        <X units="km">-3211.9087011381498</X>
                        <Y units="km">3672.9973282470201</Y>
                        <Z units="km">4723.6923567574704</Z>
                        <X_DOT units="km/s">-3.1873097332606202</X_DOT>
                        <Y_DOT units="km/s">-6.3873104766792101</Y_DOT>
                        <Z_DOT units="km/s">2.78835354408525</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-293T20:01:00.000Z</EPOCH>
                        <X units="km">4216.7608534437104</X>
                        <Y units="km">2242.2823726448501</Y>
                        <Z units="km">-4848.5662322588096</Z>
                        <X_DOT units="km/s">-0.90361154123756005</X_DOT>
                        <Y_DOT units="km/s">7.1608718537970102</Y_DOT>
                        <Z_DOT units="km/s">2.5266460283314198</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-293T21:01:00.000Z</EPOCH>
                        <X units="km">-1939.4229279142301</X>
                        <Y units="km">-6410.0190492547899</Y>
                        <Z units="km">1155.1982941890899</Z>
                        <X_DOT units="km/s">4.3089842962663703</X_DOT>
                        <Y_DOT units="km/s">-2.3729358444303599</Y_DOT>
                        <Z_DOT units="km/s">-5.87612749206445</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-293T22:01:00.000Z</EPOCH>
                        <X units="km">-1816.4109120358401</X>
                        <Y units="km">5589.6629296268502</Y>
                        <Z units="km">3408.9087299722</Z>
                        <X_DOT units="km/s">-4.38151306060543</X_DOT>
                        <Y_DOT units="km/s">-4.2571303541868</Y_DOT>
                        <Z_DOT units="km/s">4.6253451050461196</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-293T23:01:00.000Z</EPOCH>
                        <X units="km">4199.1888546853897</X>
                        <Y units="km">-418.54674408770001</Y>
                        <Z units="km">-5339.1915437768403</Z>
                        <X_DOT units="km/s">1.0637123589625399</X_DOT>
                        <Y_DOT units="km/s">7.5679315320930103</Y_DOT>
                        <Z_DOT units="km/s">0.24145663920495999</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-294T00:02:30.000Z</EPOCH>
                        <X units="km">-3023.14539750738</X>
                        <Y units="km">-5494.30718112673</Y>
                        <Z units="km">2612.7020719198499</Z>
                        <X_DOT units="km/s">3.4435704865237802</X_DOT>
                        <Y_DOT units="km/s">-4.4006993119126001</Y_DOT>
                        <Z_DOT units="km/s">-5.2461799910265299</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-294T01:02:30.000Z</EPOCH>
                        <X units="km">-543.47903429015298</X>
                        <Y units="km">6449.2324481320202</Y>
                        <Z units="km">2076.8612017405299</Z>
                        <X_DOT units="km/s">-4.8109806219820097</X_DOT>
                        <Y_DOT units="km/s">-2.2010520507331202</Y_DOT>
                        <Z_DOT units="km/s">5.5411111731598703</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-294T02:02:30.000Z</EPOCH>
                        <X units="km">3721.9326853368402</X>
                        <Y units="km">-2383.41261523101</Y>
                        <Z units="km">-5174.2499189876198</Z>
                        <X_DOT units="km/s">2.4557770950670901</X_DOT>
                        <Y_DOT units="km/s">7.08501668889319</Y_DOT>
                        <Z_DOT units="km/s">-1.5006801610482099</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-294T03:02:30.000Z</EPOCH>
                        <X units="km">-4004.4324402864399</X>
                        <Y units="km">-3526.27384524529</Y>
                        <Z units="km">4200.6057049552201</Z>
                        <X_DOT units="km/s">1.79571407978634</X_DOT>
                        <Y_DOT units="km/s">-6.4654925182050604</Y_DOT>
                        <Z_DOT units="km/s">-3.7052158655185998</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-294T04:02:30.000Z</EPOCH>
                        <X units="km">1213.67076814551</X>
                        <Y units="km">6691.4356937021503</Y>
                        <Z units="km">26.948443850058901</Z>
                        <X_DOT units="km/s">-4.6679486684734099</X_DOT>
                        <Y_DOT units="km/s">0.81318184303623997</Y_DOT>
                        <Z_DOT units="km/s">6.0165349099391596</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-294T05:02:30.000Z</EPOCH>
                        <X units="km">2548.5509257742801</X>
                        <Y units="km">-4646.6143221335997</Y>
                        <Z units="km">-4266.2891843962698</Z>
                        <X_DOT units="km/s">3.9320167849066698</X_DOT>
                        <Y_DOT units="km/s">5.4741390502357596</Y_DOT>
                        <Z_DOT units="km/s">-3.6205016882483898</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-294T06:02:30.000Z</EPOCH>
                        <X units="km">-4320.3799599071699</X>
                        <Y units="km">-1002.7128809561</Y>
                        <Z units="km">5140.3685798173301</Z>
                        <X_DOT units="km/s">-0.16068078295263</X_DOT>
                        <Y_DOT units="km/s">-7.4953683986132402</Y_DOT>
                        <Z_DOT units="km/s">-1.5945717784781399</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-294T07:02:30.000Z</EPOCH>
                        <X units="km">2777.5566535647499</X>
                        <Y units="km">5870.6559988549197</Y>
                        <Z units="km">-2026.1872421276801</Z>
                        <X_DOT units="km/s">-3.7449480822379599</X_DOT>
                        <Y_DOT units="km/s">3.68580933274787</Y_DOT>
                        <Z_DOT units="km/s">5.5659458626200804</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-294T08:02:30.000Z</EPOCH>
                        <X units="km">944.25291367628995</X>
                        <Y units="km">-6168.8548981537697</Y>
                        <Z units="km">-2704.4357968742202</Z>
                        <X_DOT units="km/s">4.7648950776142502</X_DOT>
                        <Y_DOT units="km/s">2.9969019325156001</Y_DOT>
                        <Z_DOT units="km/s">-5.1887521728029098</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-294T09:02:30.000Z</EPOCH>
                        <X units="km">-3915.7525628704898</X>
                        <Y units="km">1674.32119623582</Y>
                        <Z units="km">5288.0667634123702</Z>
                        <X_DOT units="km/s">-2.10149464583795</X_DOT>
                        <Y_DOT units="km/s">-7.3309795679059002</Y_DOT>
                        <Z_DOT units="km/s">0.76063139696541004</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-294T10:02:30.000Z</EPOCH>
                        <X units="km">3888.98656344954</X>
                        <Y units="km">4120.8001165448204</Y>
                        <Z units="km">-3768.96549786889</Z>
                        <X_DOT units="km/s">-2.19298742096134</X_DOT>
                        <Y_DOT units="km/s">5.96253326087845</Y_DOT>
                        <Z_DOT units="km/s">4.2614120787224303</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-294T11:02:30.000Z</EPOCH>
                        <X units="km">-828.51463073215302</X>
                        <Y units="km">-6708.67369655314</Y>
                        <Z units="km">-726.63145639375102</Z>
                        <X_DOT units="km/s">4.8087716574508601</X_DOT>
                        <Y_DOT units="km/s">0.043250150641389998</Y_DOT>
                        <Z_DOT units="km/s">-5.9629205886997596</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-294T12:02:30.000Z</EPOCH>
                        <X units="km">-2852.1989682408298</X>
                        <Y units="km">4079.2151688877302</Y>
                        <Z units="km">4620.8852140182198</Z>
                        <X_DOT units="km/s">-3.7036156265337699</X_DOT>
                        <Y_DOT units="km/s">-6.0010093025530402</Y_DOT>
                        <Z_DOT units="km/s">2.9994461479451702</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-294T13:02:30.000Z</EPOCH>
                        <X units="km">4359.1681600001402</X>
                        <Y units="km">1723.83482324837</Y>
                        <Z units="km">-4933.8554628173997</Z>
                        <X_DOT units="km/s">-0.26946041603097998</X_DOT>
                        <Y_DOT units="km/s">7.2855519080951803</Y_DOT>
                        <Z_DOT units="km/s">2.3073196904134798</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-294T14:02:30.000Z</EPOCH>
                        <X units="km">-2473.7011133685601</X>
                        <Y units="km">-6180.4873828555501</Y>
                        <Z units="km">1363.0885900901999</Z>
                        <X_DOT units="km/s">4.0475388282881797</X_DOT>
                        <Y_DOT units="km/s">-2.9135905688660402</Y_DOT>
                        <Z_DOT units="km/s">-5.8193344204137798</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-294T15:02:30.000Z</EPOCH>
                        <X units="km">-1305.67110041768</X>
                        <Y units="km">5827.0731299729096</Y>
                        <Z units="km">3242.5438657261502</Z>
                        <X_DOT units="km/s">-4.6957844918397598</X_DOT>
                        <Y_DOT units="km/s">-3.72182394922593</Y_DOT>
                        <Z_DOT units="km/s">4.7753670093588996</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-294T16:02:30.000Z</EPOCH>
                        <X units="km">4108.3758087131901</X>
                        <Y units="km">-937.90426349069105</Y>
                        <Z units="km">-5343.38940097458</Z>
                        <X_DOT units="km/s">1.70868839589157</X_DOT>
                        <Y_DOT units="km/s">7.4531623104757996</Y_DOT>
                        <Z_DOT units="km/s">0.0029917851764299998</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-294T17:02:30.000Z</EPOCH>
                        <X units="km">-3715.5773146144602</X>
                        <Y units="km">-4671.0754767341105</Y>
                        <Z units="km">3242.0717003721902</Z>
                        <X_DOT units="km/s">2.6037790957931701</X_DOT>
                        <Y_DOT units="km/s">-5.3989694873504002</Y_DOT>
                        <Z_DOT units="km/s">-4.7776965922327204</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-294T18:02:30.000Z</EPOCH>
                        <X units="km">469.46540569261703</X>
                        <Y units="km">6643.8291659095003</Y>
                        <Z units="km">1364.5030788137401</Z>
                        <X_DOT units="km/s">-4.9108270497350297</X_DOT>
                        <Y_DOT units="km/s">-0.85800603614580995</Y_DOT>
                        <Z_DOT units="km/s">5.8158768739878299</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-294T19:02:30.000Z</EPOCH>
                        <X units="km">3174.1537918732001</X>
                        <Y units="km">-3444.2273409771801</Y>
                        <Z units="km">-4935.6954979154698</Z>
                        <X_DOT units="km/s">3.4179301663764599</X_DOT>
                        <Y_DOT units="km/s">6.4429997242922799</Y_DOT>
                        <Z_DOT units="km/s">-2.3030062260202002</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-294T20:03:00.000Z</EPOCH>
                        <X units="km">-4321.02247148683</X>
                        <Y units="km">-2632.2700622960701</Y>
                        <Z units="km">4528.1813177539898</Z>
                        <X_DOT units="km/s">0.88049749780124997</X_DOT>
                        <Y_DOT units="km/s">-6.9210665163803098</Y_DOT>
                        <Z_DOT units="km/s">-3.1751625186072299</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-294T21:03:00.000Z</EPOCH>
                        <X units="km">2048.7115025407202</X>
                        <Y units="km">6462.9031870773797</Y>
                        <Z units="km">-544.31704763778498</Z>
                        <X_DOT units="km/s">-4.38801732105774</X_DOT>
                        <Y_DOT units="km/s">1.88622269298016</Y_DOT>
                        <Z_DOT units="km/s">5.9847579354802498</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-294T22:03:00.000Z</EPOCH>
                        <X units="km">1842.66111557561</X>
                        <Y units="km">-5262.3647951490202</Y>
                        <Z units="km">-3897.8045912622702</Z>
                        <X_DOT units="km/s">4.5067555705609399</X_DOT>
                        <Y_DOT units="km/s">4.6178905439672402</Y_DOT>
                        <Z_DOT units="km/s">-4.1132480428504001</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-294T23:03:00.000Z</EPOCH>
                        <X units="km">-4290.0577718674804</X>
                        <Y units="km">-21.812279601928999</Y>
                        <Z units="km">5261.9794047946898</Z>
                        <X_DOT units="km/s">-1.14323068606572</X_DOT>
                        <Y_DOT units="km/s">-7.5174974138132704</Y_DOT>
                        <Z_DOT units="km/s">-0.96274677500080996</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-295T00:03:00.000Z</EPOCH>
                        <X units="km">3447.5167374566499</X>
                        <Y units="km">5285.6708023560504</Y>
                        <Z units="km">-2543.7464201693901</Z>
                        <X_DOT units="km/s">-3.1155731135564402</X_DOT>
                        <Y_DOT units="km/s">4.5706500279871296</Y_DOT>
                        <Z_DOT units="km/s">5.2887916537473503</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-295T01:03:00.000Z</EPOCH>
                        <X units="km">92.376140589086305</X>
                        <Y units="km">-6436.0516496741302</Y>
                        <Z units="km">-2195.2333236567601</Z>
                        <X_DOT units="km/s">4.97904832264269</X_DOT>
                        <Y_DOT units="km/s">1.9350346643410601</Y_DOT>
                        <Z_DOT units="km/s">-5.4858624713075903</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-295T02:03:00.000Z</EPOCH>
                        <X units="km">-3541.9997502173801</X>
                        <Y units="km">2583.2335520474699</Y>
                        <Z units="km">5185.1391888562403</Z>
                        <X_DOT units="km/s">-2.9904117940978998</X_DOT>
                        <Y_DOT units="km/s">-6.9166938127912898</Y_DOT>
                        <Z_DOT units="km/s">1.3968517277999399</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-295T03:03:00.000Z</EPOCH>
                        <X units="km">4282.8514192290204</X>
                        <Y units="km">3274.85228833467</Y>
                        <Z units="km">-4152.4510043768496</Z>
                        <X_DOT units="km/s">-1.31785590631687</X_DOT>
                        <Y_DOT units="km/s">6.5161610769129599</Y_DOT>
                        <Z_DOT units="km/s">3.7831489844760999</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-295T04:03:00.000Z</EPOCH>
                        <X units="km">-1685.8570705454099</X>
                        <Y units="km">-6583.6787285305099</Y>
                        <Z units="km">-155.58370794369</Z>
                        <X_DOT units="km/s">4.6252163684720102</X_DOT>
                        <Y_DOT units="km/s">-1.0512651477249999</Y_DOT>
                        <Z_DOT units="km/s">-6.0166507263372804</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-295T05:03:19.000Z</EPOCH>
                        <X units="km">-2279.80254352254</X>
                        <Y units="km">4667.6488110428099</Y>
                        <Z units="km">4376.2080156222301</Z>
                        <X_DOT units="km/s">-4.2986039943219199</X_DOT>
                        <Y_DOT units="km/s">-5.3331805359746598</Y_DOT>
                        <Z_DOT units="km/s">3.4355946940036599</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-295T06:03:19.000Z</EPOCH>
                        <X units="km">4426.4271516848103</X>
                        <Y units="km">895.13717780218303</Y>
                        <Z units="km">-5090.9354524290002</Z>
                        <X_DOT units="km/s">0.60228410562597001</X_DOT>
                        <Y_DOT units="km/s">7.4015669331635099</Y_DOT>
                        <Z_DOT units="km/s">1.82471872511019</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-295T07:03:19.000Z</EPOCH>
                        <X units="km">-3129.4200814668702</X>
                        <Y units="km">-5756.5129751914501</Y>
                        <Z units="km">1800.0747752136899</Z>
                        <X_DOT units="km/s">3.57288269038578</X_DOT>
                        <Y_DOT units="km/s">-3.7247090267284499</Y_DOT>
                        <Z_DOT units="km/s">-5.6654467017189596</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-295T08:03:19.000Z</EPOCH>
                        <X units="km">-571.26525769714101</X>
                        <Y units="km">6134.3489332920099</Y>
                        <Z units="km">2868.2542291946602</Z>
                        <X_DOT units="km/s">-4.9880639279559702</X_DOT>
                        <Y_DOT units="km/s">-2.8470484549205102</Y_DOT>
                        <Z_DOT units="km/s">5.0710514026427402</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-295T09:03:19.000Z</EPOCH>
                        <X units="km">3864.8048640946699</X>
                        <Y units="km">-1740.4637118559001</Y>
                        <Z units="km">-5323.6936434127301</Z>
                        <X_DOT units="km/s">2.5407415021647299</X_DOT>
                        <Y_DOT units="km/s">7.1942224458306896</Y_DOT>
                        <Z_DOT units="km/s">-0.51043909930984999</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-295T10:03:19.000Z</EPOCH>
                        <X units="km">-4152.3211408479401</X>
                        <Y units="km">-3997.18296336295</Y>
                        <Z units="km">3592.8638304656902</Z>
                        <X_DOT units="km/s">1.8749015427351501</X_DOT>
                        <Y_DOT units="km/s">-5.9562326617140604</Y_DOT>
                        <Z_DOT units="km/s">-4.4457433577541501</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-295T11:03:19.000Z</EPOCH>
                        <X units="km">1248.34292885799</X>
                        <Y units="km">6620.8430310113499</Y>
                        <Z units="km">917.47817555714005</Z>
                        <X_DOT units="km/s">-4.8515115149090704</X_DOT>
                        <Y_DOT units="km/s">0.083341349148829999</Y_DOT>
                        <Z_DOT units="km/s">5.92608490233411</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-295T12:03:19.000Z</EPOCH>
                        <X units="km">2657.8537750482601</X>
                        <Y units="km">-4091.0386790481698</Y>
                        <Z units="km">-4742.4103004435301</Z>
                        <X_DOT units="km/s">4.0756562676252797</X_DOT>
                        <Y_DOT units="km/s">5.8510575312145203</Y_DOT>
                        <Z_DOT units="km/s">-2.7692202207908498</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-295T13:03:19.000Z</EPOCH>
                        <X units="km">-4490.3426470141803</X>
                        <Y units="km">-1608.5911147311699</Y>
                        <Z units="km">4832.05232798211</Z>
                        <X_DOT units="km/s">-0.14986956236433999</X_DOT>
                        <Y_DOT units="km/s">-7.2301188468906998</Y_DOT>
                        <Z_DOT units="km/s">-2.5412884478393498</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-295T14:03:19.000Z</EPOCH>
                        <X units="km">2873.99205318439</X>
                        <Y units="km">6053.1384517340903</Y>
                        <Z units="km">-1173.3888660375601</Z>
                        <X_DOT units="km/s">-3.9065328720732202</X_DOT>
                        <Y_DOT units="km/s">2.9843353830336801</Y_DOT>
                        <Z_DOT units="km/s">5.86869845809544</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-295T15:03:19.000Z</EPOCH>
                        <X units="km">1000.92340950664</X>
                        <Y units="km">-5784.9384659428397</Y>
                        <Z units="km">-3434.9308959154801</Z>
                        <X_DOT units="km/s">4.9500145121247803</X_DOT>
                        <Y_DOT units="km/s">3.58525756889598</Y_DOT>
                        <Z_DOT units="km/s">-4.6074187578875101</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-295T16:03:19.000Z</EPOCH>
                        <X units="km">-4083.4886015431798</X>
                        <Y units="km">1024.74707642146</Y>
                        <Z units="km">5326.4198198198701</Z>
                        <X_DOT units="km/s">-2.1642523805468401</X_DOT>
                        <Y_DOT units="km/s">-7.3481253569716198</Y_DOT>
                        <Z_DOT units="km/s">-0.24751444698394001</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-295T17:03:19.000Z</EPOCH>
                        <X units="km">4036.3102494742102</X>
                        <Y units="km">4527.5889452070296</Y>
                        <Z units="km">-3083.9599344937701</Z>
                        <X_DOT units="km/s">-2.30721555328229</X_DOT>
                        <Y_DOT units="km/s">5.3956927257295302</Y_DOT>
                        <Z_DOT units="km/s">4.9103088496509404</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-295T18:03:19.000Z</EPOCH>
                        <X units="km">-836.26487705350405</X>
                        <Y units="km">-6555.5987789502396</Y>
                        <Z units="km">-1600.32772927834</Z>
                        <X_DOT units="km/s">5.0117908974473302</X_DOT>
                        <Y_DOT units="km/s">0.75422636466837001</Y_DOT>
                        <Z_DOT units="km/s">-5.74184867564896</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-295T19:03:19.000Z</EPOCH>
                        <X units="km">-2993.7792633141498</X>
                        <Y units="km">3484.69822541033</Y>
                        <Z units="km">5000.5884368628604</Z>
                        <X_DOT units="km/s">-3.83629917042887</X_DOT>
                        <Y_DOT units="km/s">-6.2986551151153503</Y_DOT>
                        <Z_DOT units="km/s">2.0838188012258101</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-295T20:03:19.000Z</EPOCH>
                        <X units="km">4540.3567013006405</X>
                        <Y units="km">2291.5246853311401</Y>
                        <Z units="km">-4521.9372620070299</Z>
                        <X_DOT units="km/s">-0.31477780766947</X_DOT>
                        <Y_DOT units="km/s">6.9385369052975303</Y_DOT>
                        <Z_DOT units="km/s">3.2017711977492098</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-295T21:03:19.000Z</EPOCH>
                        <X units="km">-2550.4700755579001</X>
                        <Y units="km">-6281.82266191079</Y>
                        <Z units="km">479.92005992855098</Z>
                        <X_DOT units="km/s">4.2409940398299</X_DOT>
                        <Y_DOT units="km/s">-2.1897832351338198</Y_DOT>
                        <Z_DOT units="km/s">-5.9944703693462102</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-295T22:03:19.000Z</EPOCH>
                        <X units="km">-1396.5395865860701</X>
                        <Y units="km">5380.64228093568</Y>
                        <Z units="km">3905.1892908172099</Z>
                        <X_DOT units="km/s">-4.8857297583259998</X_DOT>
                        <Y_DOT units="km/s">-4.2520828546076004</Y_DOT>
                        <Z_DOT units="km/s">4.0945859891651297</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-295T23:03:19.000Z</EPOCH>
                        <X units="km">4298.4117165851103</X>
                        <Y units="km">-297.92503475945801</Y>
                        <Z units="km">-5267.6476151263596</Z>
                        <X_DOT units="km/s">1.7451975145536001</X_DOT>
                        <Y_DOT units="km/s">7.3764174683601</Y_DOT>
                        <Z_DOT units="km/s">1.00547162881598</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-296T00:03:19.000Z</EPOCH>
                        <X units="km">-3856.7588624780401</X>
                        <Y units="km">-5009.3322259909801</Y>
                        <Z units="km">2487.2582485549501</Z>
                        <X_DOT units="km/s">2.7556019613357798</X_DOT>
                        <Y_DOT units="km/s">-4.7766584891989901</Y_DOT>
                        <Z_DOT units="km/s">-5.3232617015348298</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-296T01:03:19.000Z</EPOCH>
                        <X units="km">448.05909879952998</X>
                        <Y units="km">6412.7361329981004</Y>
                        <Z units="km">2208.4128714478902</Z>
                        <X_DOT units="km/s">-5.1327754120117604</X_DOT>
                        <Y_DOT units="km/s">-1.5381154002386901</Y_DOT>
                        <Z_DOT units="km/s">5.4754940012653996</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-296T02:03:19.000Z</EPOCH>
                        <X units="km">3343.9384124967801</X>
                        <Y units="km">-2828.3951202972498</Y>
                        <Z units="km">-5207.7577830896798</Z>
                        <X_DOT units="km/s">3.53512679614242</X_DOT>
                        <Y_DOT units="km/s">6.6468531222288698</Y_DOT>
                        <Z_DOT units="km/s">-1.34366400696396</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-296T03:03:19.000Z</EPOCH>
                        <X units="km">-4532.6959451777702</X>
                        <Y units="km">-2945.52223188367</Y>
                        <Z units="km">4110.4385591468599</Z>
                        <X_DOT units="km/s">0.79854770957445997</X_DOT>
                        <Y_DOT units="km/s">-6.5906344182933099</Y_DOT>
                        <Z_DOT units="km/s">-3.8316448353305601</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-296T04:03:19.000Z</EPOCH>
                        <X units="km">2234.98043671187</X>
                        <Y units="km">6420.5144770957704</Y>
                        <Z units="km">171.88811395643799</Z>
                        <X_DOT units="km/s">-4.5294811447642003</X_DOT>
                        <Y_DOT units="km/s">1.40625747503373</Y_DOT>
                        <Z_DOT units="km/s">6.0130541107696498</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-296T05:03:19.000Z</EPOCH>
                        <X units="km">1829.28941600385</X>
                        <Y units="km">-4899.3115518976301</Y>
                        <Z units="km">-4351.3316622047396</Z>
                        <X_DOT units="km/s">4.7591931209303402</X_DOT>
                        <Y_DOT units="km/s">4.8696643045069496</Y_DOT>
                        <Z_DOT units="km/s">-3.4889934759912902</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-296T06:03:19.000Z</EPOCH>
                        <X units="km">-4461.9548991647398</X>
                        <Y units="km">-423.612043942291</Y>
                        <Z units="km">5099.9311914764503</Z>
                        <X_DOT units="km/s">-1.3076284312666999</X_DOT>
                        <Y_DOT units="km/s">-7.3463103563102603</Y_DOT>
                        <Z_DOT units="km/s">-1.75153771207304</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-296T07:03:19.000Z</EPOCH>
                        <X units="km">3668.0336725137599</X>
                        <Y units="km">5408.7998605001403</Y>
                        <Z units="km">-1890.43231675121</Z>
                        <X_DOT units="km/s">-3.1712831203587202</X_DOT>
                        <Y_DOT units="km/s">4.1094235335630103</Y_DOT>
                        <Z_DOT units="km/s">5.6256828035618502</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-296T08:03:19.000Z</EPOCH>
                        <X units="km">-1.7499298192181001</X>
                        <Y units="km">-6185.3151721303802</Y>
                        <Z units="km">-2828.4158018081598</Z>
                        <X_DOT units="km/s">5.2110018529301199</X_DOT>
                        <Y_DOT units="km/s">2.3253216985680001</Y_DOT>
                        <Z_DOT units="km/s">-5.1036029768978501</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-296T09:03:19.000Z</EPOCH>
                        <X units="km">-3650.0689283735801</X>
                        <Y units="km">2154.8793516067699</Y>
                        <Z units="km">5304.1797504791502</Z>
                        <X_DOT units="km/s">-3.2169864684711902</X_DOT>
                        <Y_DOT units="km/s">-6.9303756665901703</Y_DOT>
                        <Z_DOT units="km/s">0.59754668988041004</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-296T10:03:19.000Z</EPOCH>
                        <X units="km">4508.9766489362901</X>
                        <Y units="km">3543.3524108192901</Y>
                        <Z units="km">-3663.7362638442701</Z>
                        <X_DOT units="km/s">-1.27695550516789</X_DOT>
                        <Y_DOT units="km/s">6.1439453636053196</Y_DOT>
                        <Z_DOT units="km/s">4.3755783370510501</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-296T11:03:19.000Z</EPOCH>
                        <X units="km">-1850.8980082453299</X>
                        <Y units="km">-6483.4426571120703</Y>
                        <Z units="km">-870.89198787989994</Z>
                        <X_DOT units="km/s">4.8043993787825503</X_DOT>
                        <Y_DOT units="km/s">-0.58266140215793005</Y_DOT>
                        <Z_DOT units="km/s">-5.9381465868509897</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-296T12:03:19.000Z</EPOCH>
                        <X units="km">-2223.8640520968902</X>
                        <Y units="km">4377.9264777866301</Y>
                        <Z units="km">4692.1131876190902</Z>
                        <X_DOT units="km/s">-4.6108744471779302</X_DOT>
                        <Y_DOT units="km/s">-5.4141621731608902</Y_DOT>
                        <Z_DOT units="km/s">2.8546587532843599</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-296T13:03:19.000Z</EPOCH>
                        <X units="km">4612.7522744305697</X>
                        <Y units="km">1127.05966065283</Y>
                        <Z units="km">-4875.0656452643298</Z>
                        <X_DOT units="km/s">0.84184923840257997</X_DOT>
                        <Y_DOT units="km/s">7.1920129791180596</Y_DOT>
                        <Z_DOT units="km/s">2.4590420541835201</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-296T14:03:19.000Z</EPOCH>
                        <X units="km">-3410.4781386385498</X>
                        <Y units="km">-5749.4479457297102</Y>
                        <Z units="km">1220.3722967937499</Z>
                        <X_DOT units="km/s">3.5958180621354998</X_DOT>
                        <Y_DOT units="km/s">-3.3872975509403198</Y_DOT>
                        <Z_DOT units="km/s">-5.85934465734202</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-296T15:03:19.000Z</EPOCH>
                        <X units="km">-416.56097939282</X>
                        <Y units="km">5892.3472072356899</Y>
                        <Z units="km">3358.4797314064499</Z>
                        <X_DOT units="km/s">-5.25375859569096</X_DOT>
                        <Y_DOT units="km/s">-3.0460504210122101</Y_DOT>
                        <Z_DOT units="km/s">4.6716310140507504</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-296T16:03:19.000Z</EPOCH>
                        <X units="km">3958.3516996483399</X>
                        <Y units="km">-1454.77427357026</Y>
                        <Z units="km">-5340.6535309435103</Z>
                        <X_DOT units="km/s">2.8400796191225499</X_DOT>
                        <Y_DOT units="km/s">7.0977333511982597</Y_DOT>
                        <Z_DOT units="km/s">0.16905132365938999</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-296T17:03:19.000Z</EPOCH>
                        <X units="km">-4419.9241212750703</X>
                        <Y units="km">-4104.5751915488599</Y>
                        <Z units="km">3123.2328016250599</Z>
                        <X_DOT units="km/s">1.77858770881804</X_DOT>
                        <Y_DOT units="km/s">-5.63952058312384</Y_DOT>
                        <Z_DOT units="km/s">-4.8771331373382099</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-296T18:03:19.000Z</EPOCH>
                        <X units="km">1478.2076090011701</X>
                        <Y units="km">6462.4124397209998</Y>
                        <Z units="km">1507.3862755895</Z>
                        <X_DOT units="km/s">-5.0338761919877903</X_DOT>
                        <Y_DOT units="km/s">-0.20532590406223</Y_DOT>
                        <Z_DOT units="km/s">5.770277125622</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-296T19:03:19.000Z</EPOCH>
                        <X units="km">2646.41017166247</X>
                        <Y units="km">-3793.4949363133101</Y>
                        <Z units="km">-4990.1949130881603</Z>
                        <X_DOT units="km/s">4.3916798079803403</X_DOT>
                        <Y_DOT units="km/s">5.8822468908944803</Y_DOT>
                        <Z_DOT units="km/s">-2.1475044199664901</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-296T20:03:19.000Z</EPOCH>
                        <X units="km">-4707.1575393564399</X>
                        <Y units="km">-1815.12752005117</Y>
                        <Z units="km">4544.5828747043397</Z>
                        <X_DOT units="km/s">-0.35071231260167002</X_DOT>
                        <Y_DOT units="km/s">-6.9817994818507598</Y_DOT>
                        <Z_DOT units="km/s">-3.1444499556900198</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-296T21:03:19.000Z</EPOCH>
                        <X units="km">3147.5423311445002</X>
                        <Y units="km">6002.1923350789202</Y>
                        <Z units="km">-575.27591720232897</Z>
                        <X_DOT units="km/s">-3.9794100060515398</X_DOT>
                        <Y_DOT units="km/s">2.6507394536037401</Y_DOT>
                        <Z_DOT units="km/s">5.9803856567993599</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-296T22:03:19.000Z</EPOCH>
                        <X units="km">885.808502257344</X>
                        <Y units="km">-5519.9477831495396</Y>
                        <Z units="km">-3875.7829318724198</Z>
                        <X_DOT units="km/s">5.2384880339359299</X_DOT>
                        <Y_DOT units="km/s">3.7401814985807902</Y_DOT>
                        <Z_DOT units="km/s">-4.1387824712285903</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-296T23:03:19.000Z</EPOCH>
                        <X units="km">-4218.14977348105</X>
                        <Y units="km">751.91454459311899</Y>
                        <Z units="km">5266.6040377156396</Z>
                        <X_DOT units="km/s">-2.4431969061861998</X_DOT>
                        <Y_DOT units="km/s">-7.2050994186790902</Y_DOT>
                        <Z_DOT units="km/s">-0.92796303924118995</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-297T00:03:19.000Z</EPOCH>
                        <X units="km">4314.5710489066296</X>
                        <Y units="km">4590.5270231813201</Y>
                        <Z units="km">-2570.09164578941</Z>
                        <X_DOT units="km/s">-2.2583594200589499</X_DOT>
                        <Y_DOT units="km/s">5.0670280909603003</Y_DOT>
                        <Z_DOT units="km/s">5.2719802417053501</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-297T01:03:19.000Z</EPOCH>
                        <X units="km">-1039.13197544947</X>
                        <Y units="km">-6361.6492757871601</Y>
                        <Z units="km">-2167.0844209752699</Z>
                        <X_DOT units="km/s">5.2312355374262998</X_DOT>
                        <Y_DOT units="km/s">1.0114051015318299</Y_DOT>
                        <Z_DOT units="km/s">-5.4996324254370297</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-297T02:03:19.000Z</EPOCH>
                        <X units="km">-3026.2317187324002</X>
                        <Y units="km">3184.3107599077998</Y>
                        <Z units="km">5177.7110876283596</Z>
                        <X_DOT units="km/s">-4.1516997119518102</X_DOT>
                        <Y_DOT units="km/s">-6.2809932987873998</Y_DOT>
                        <Z_DOT units="km/s">1.42974430736165</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-297T03:03:19.000Z</EPOCH>
                        <X units="km">4782.1334375066299</X>
                        <Y units="km">2459.1707826890301</Y>
                        <Z units="km">-4170.4291349006198</Z>
                        <X_DOT units="km/s">-0.15152589943653</X_DOT>
                        <Y_DOT units="km/s">6.6612142796599496</Y_DOT>
                        <Z_DOT units="km/s">3.7570628946948998</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-297T04:03:19.000Z</EPOCH>
                        <X units="km">-2811.4501356742799</X>
                        <Y units="km">-6187.7216264853796</Y>
                        <Z units="km">-125.861814898566</Z>
                        <X_DOT units="km/s">4.3596240627047704</X_DOT>
                        <Y_DOT units="km/s">-1.86790217938884</Y_DOT>
                        <Z_DOT units="km/s">-6.0171689580721601</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-297T05:03:19.000Z</EPOCH>
                        <X units="km">-1322.7668636998101</X>
                        <Y units="km">5095.70914052843</Y>
                        <Z units="km">4292.46011439429</Z>
                        <X_DOT units="km/s">-5.1917383758842899</X_DOT>
                        <Y_DOT units="km/s">-4.3638989542182296</Y_DOT>
                        <Z_DOT units="km/s">3.56673777926573</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-297T06:03:19.000Z</EPOCH>
                        <X units="km">4469.0292687971496</X>
                        <Y units="km">-48.451344747070202</Y>
                        <Z units="km">-5131.7486393336803</Z>
                        <X_DOT units="km/s">1.99749629695516</X_DOT>
                        <Y_DOT units="km/s">7.1899611374159997</Y_DOT>
                        <Z_DOT units="km/s">1.6708024002575199</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-297T07:03:19.000Z</EPOCH>
                        <X units="km">-4137.7769739140604</X>
                        <Y units="km">-5030.3048127022003</Y>
                        <Z units="km">1934.1619872946201</Z>
                        <X_DOT units="km/s">2.75758760829881</X_DOT>
                        <Y_DOT units="km/s">-4.43659533081125</Y_DOT>
                        <Z_DOT units="km/s">-5.6082068102436802</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-297T08:03:19.000Z</EPOCH>
                        <X units="km">617.31122220162104</X>
                        <Y units="km">6185.9224169836698</Y>
                        <Z units="km">2746.4653958913</Z>
                        <X_DOT units="km/s">-5.3862599694818103</X_DOT>
                        <Y_DOT units="km/s">-1.7627776630507701</Y_DOT>
                        <Z_DOT units="km/s">5.1552741518676601</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-297T09:03:19.000Z</EPOCH>
                        <X units="km">3419.7284284889702</X>
                        <Y units="km">-2534.52594778088</Y>
                        <Z units="km">-5309.0670897467298</Z>
                        <X_DOT units="km/s">3.8408303632172802</X_DOT>
                        <Y_DOT units="km/s">6.5784407079402998</Y_DOT>
                        <Z_DOT units="km/s">-0.66995206823516995</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-297T10:03:19.000Z</EPOCH>
                        <X units="km">-4794.5920933199995</X>
                        <Y units="km">-3077.1277159784499</Y>
                        <Z units="km">3696.8488884920398</Z>
                        <X_DOT units="km/s">0.68147138364433002</X_DOT>
                        <Y_DOT units="km/s">-6.2851232151673804</Y_DOT>
                        <Z_DOT units="km/s">-4.3349813043929402</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-297T11:03:19.000Z</EPOCH>
                        <X units="km">2476.9572026782798</X>
                        <Y units="km">6285.0326339231697</Y>
                        <Z units="km">777.24801245675906</Z>
                        <X_DOT units="km/s">-4.6932311701825196</X_DOT>
                        <Y_DOT units="km/s">1.10328351775919</Y_DOT>
                        <Z_DOT units="km/s">5.9508517825464899</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-297T12:03:19.000Z</EPOCH>
                        <X units="km">1798.2076513186801</X>
                        <Y units="km">-4604.2123406815599</Y>
                        <Z units="km">-4674.7478402855204</Z>
                        <X_DOT units="km/s">5.0746469511104602</X_DOT>
                        <Y_DOT units="km/s">4.9299404121006001</Y_DOT>
                        <Z_DOT units="km/s">-2.90985350356739</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-297T13:03:19.000Z</EPOCH>
                        <X units="km">-4665.8399002295</X>
                        <Y units="km">-646.58781939395203</Y>
                        <Z units="km">4889.8761110594696</Z>
                        <X_DOT units="km/s">-1.52763940969958</X_DOT>
                        <Y_DOT units="km/s">-7.11924240895764</Y_DOT>
                        <Z_DOT units="km/s">-2.3949197026868401</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-297T14:03:19.000Z</EPOCH>
                        <X units="km">3946.47754625474</X>
                        <Y units="km">5384.0376159347097</Y>
                        <Z units="km">-1310.3510986020799</Z>
                        <X_DOT units="km/s">-3.2212916611157398</X_DOT>
                        <Y_DOT units="km/s">3.77186316661582</Y_DOT>
                        <Z_DOT units="km/s">5.8310239823227601</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-297T15:03:19.000Z</EPOCH>
                        <X units="km">-134.60026723118199</X>
                        <Y units="km">-5931.9021426063</Y>
                        <Z units="km">-3324.9544146400199</Z>
                        <X_DOT units="km/s">5.4902038507061803</X_DOT>
                        <Y_DOT units="km/s">2.5074731961789798</Y_DOT>
                        <Z_DOT units="km/s">-4.7078742144290597</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-297T16:03:19.000Z</EPOCH>
                        <X units="km">-3767.0670210756898</X>
                        <Y units="km">1870.8580431431899</Y>
                        <Z units="km">5329.8564888646697</Z>
                        <X_DOT units="km/s">-3.5056590793942299</X_DOT>
                        <Y_DOT units="km/s">-6.81462557600506</Y_DOT>
                        <Z_DOT units="km/s">-0.088315966865170001</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-297T17:03:19.000Z</EPOCH>
                        <X units="km">4783.2334849244598</X>
                        <Y units="km">3633.2129518511501</Y>
                        <Z units="km">-3197.3260843636799</Z>
                        <X_DOT units="km/s">-1.2071058137480699</X_DOT>
                        <Y_DOT units="km/s">5.8213098844248501</Y_DOT>
                        <Z_DOT units="km/s">4.8165177519615696</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-297T18:03:19.000Z</EPOCH>
                        <X units="km">-2065.7613509809999</X>
                        <Y units="km">-6309.9918122170602</Y>
                        <Z units="km">-1465.2419466986501</Z>
                        <X_DOT units="km/s">5.0081796434927597</X_DOT>
                        <Y_DOT units="km/s">-0.30413802650804</Y_DOT>
                        <Z_DOT units="km/s">-5.7870532294905201</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-297T19:03:19.000Z</EPOCH>
                        <X units="km">-2238.2943095784899</X>
                        <Y units="km">4075.0400987401499</Y>
                        <Z units="km">4949.8001502385996</Z>
                        <X_DOT units="km/s">-4.9278161358567303</X_DOT>
                        <Y_DOT units="km/s">-5.4282733564506396</Y_DOT>
                        <Z_DOT units="km/s">2.2312779982766799</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-297T20:03:19.000Z</EPOCH>
                        <X units="km">4844.6124103291704</X>
                        <Y units="km">1317.95651934647</Y>
                        <Z units="km">-4594.0516521092204</Z>
                        <X_DOT units="km/s">1.02198693016158</X_DOT>
                        <Y_DOT units="km/s">6.9311580560002097</Y_DOT>
                        <Z_DOT units="km/s">3.0671480941931</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-297T21:03:19.000Z</EPOCH>
                        <X units="km">-3677.6890629619702</X>
                        <Y units="km">-5681.7629380592098</Y>
                        <Z units="km">619.714727711004</Z>
                        <X_DOT units="km/s">3.6957018951931602</X_DOT>
                        <Y_DOT units="km/s">-3.0547766309847</Y_DOT>
                        <Z_DOT units="km/s">-5.9774424667854396</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-297T22:03:19.000Z</EPOCH>
                        <X units="km">-324.57253027038098</X>
                        <Y units="km">5616.8663007260702</Y>
                        <Z units="km">3808.36935224641</Z>
                        <X_DOT units="km/s">-5.5544119091372304</X_DOT>
                        <Y_DOT units="km/s">-3.18599351229923</Y_DOT>
                        <Z_DOT units="km/s">4.2081618597194197</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-297T23:03:19.000Z</EPOCH>
                        <X units="km">4113.55299762711</X>
                        <Y units="km">-1192.1673170634899</Y>
                        <Z units="km">-5288.3115237032998</Z>
                        <X_DOT units="km/s">3.1058331820204601</X_DOT>
                        <Y_DOT units="km/s">6.9356164987800897</Y_DOT>
                        <Z_DOT units="km/s">0.85055079066479</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-298T00:03:19.000Z</EPOCH>
                        <X units="km">-4701.4499701516597</X>
                        <Y units="km">-4151.6960370991601</Y>
                        <Z units="km">2609.7057238512798</Z>
                        <X_DOT units="km/s">1.7581713680911499</X_DOT>
                        <Y_DOT units="km/s">-5.30319014122942</Y_DOT>
                        <Z_DOT units="km/s">-5.2472826382873299</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-298T01:03:19.000Z</EPOCH>
                        <X units="km">1663.3743114875499</X>
                        <Y units="km">6253.74747279241</Y>
                        <Z units="km">2080.9923456676502</Z>
                        <X_DOT units="km/s">-5.2740337625205003</X_DOT>
                        <Y_DOT units="km/s">-0.45117378589896001</Y_DOT>
                        <Z_DOT units="km/s">5.5378474475606803</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-298T02:03:19.000Z</EPOCH>
                        <X units="km">2702.3506777539001</X>
                        <Y units="km">-3496.0381333161699</Y>
                        <Z units="km">-5174.2233885144296</Z>
                        <X_DOT units="km/s">4.7032625518135402</X_DOT>
                        <Y_DOT units="km/s">5.8424406172243302</Y_DOT>
                        <Z_DOT units="km/s">-1.4950980783001799</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-298T03:03:19.000Z</EPOCH>
                        <X units="km">-4961.6123397362198</X>
                        <Y units="km">-1970.2795403728701</Y>
                        <Z units="km">4197.0925092843099</Z>
                        <X_DOT units="km/s">-0.48881811357504001</X_DOT>
                        <Y_DOT units="km/s">-6.6902430054198403</Y_DOT>
                        <Z_DOT units="km/s">-3.7089684631106201</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-298T04:03:19.000Z</EPOCH>
                        <X units="km">3398.6836803255901</X>
                        <Y units="km">5890.6480340609096</Y>
                        <Z units="km">34.022144468103001</Z>
                        <X_DOT units="km/s">-4.1243385804914299</X_DOT>
                        <Y_DOT units="km/s">2.3350172684006498</Y_DOT>
                        <Z_DOT units="km/s">6.01516157512261</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-298T05:03:19.000Z</EPOCH>
                        <X units="km">835.45028411910596</X>
                        <Y units="km">-5230.2277290372904</Y>
                        <Z units="km">-4269.0449115725996</Z>
                        <X_DOT units="km/s">5.5507504381731598</X_DOT>
                        <Y_DOT units="km/s">3.8306678588699499</Y_DOT>
                        <Z_DOT units="km/s">-3.6140320704986202</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-298T06:03:19.000Z</EPOCH>
                        <X units="km">-4409.3154496136804</X>
                        <Y units="km">509.50018103901402</Y>
                        <Z units="km">5137.8371897685502</Z>
                        <X_DOT units="km/s">-2.6773814506579701</X_DOT>
                        <Y_DOT units="km/s">-7.0006854972659198</Y_DOT>
                        <Z_DOT units="km/s">-1.6016158933145599</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-298T07:03:19.000Z</EPOCH>
                        <X units="km">4595.5636922070198</X>
                        <Y units="km">4592.9788824895904</Y>
                        <Z units="km">-2017.9877670400001</Z>
                        <X_DOT units="km/s">-2.2878939519261601</X_DOT>
                        <Y_DOT units="km/s">4.7275288259493804</Y_DOT>
                        <Z_DOT units="km/s">5.5679411348731902</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-298T08:03:19.000Z</EPOCH>
                        <X units="km">-1188.5620227074</X>
                        <Y units="km">-6123.2305121490499</Y>
                        <Z units="km">-2710.0724874005</Z>
                        <X_DOT units="km/s">5.5009857737971997</X_DOT>
                        <Y_DOT units="km/s">1.21931108156157</Y_DOT>
                        <Z_DOT units="km/s">-5.1837553268402399</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-298T09:03:19.000Z</EPOCH>
                        <X units="km">-3126.1273210958502</X>
                        <Y units="km">2892.6526475678302</Y>
                        <Z units="km">5288.0834539062998</Z>
                        <X_DOT units="km/s">-4.4504476990644299</X_DOT>
                        <Y_DOT units="km/s">-6.1935776385089802</Y_DOT>
                        <Z_DOT units="km/s">0.75199880829781995</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-298T10:05:30.000Z</EPOCH>
                        <X units="km">4990.85917886277</X>
                        <Y units="km">3374.5773265828698</Y>
                        <Z units="km">-3163.53877609643</Z>
                        <X_DOT units="km/s">-0.89283278681528999</X_DOT>
                        <Y_DOT units="km/s">5.8549145474207203</Y_DOT>
                        <Z_DOT units="km/s">4.84409004223303</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-298T11:05:30.000Z</EPOCH>
                        <X units="km">-2413.4031094125698</X>
                        <Y units="km">-6175.5480350323696</Y>
                        <Z units="km">-1504.85178321024</Z>
                        <X_DOT units="km/s">5.0021830321681104</X_DOT>
                        <Y_DOT units="km/s">-0.55630148707213001</Y_DOT>
                        <Z_DOT units="km/s">-5.7738401065734504</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-298T12:05:30.000Z</EPOCH>
                        <X units="km">-2020.9060410941499</X>
                        <Y units="km">4169.6004891266602</Y>
                        <Z units="km">4964.9599326019797</Z>
                        <X_DOT units="km/s">-5.2330604337421596</X_DOT>
                        <Y_DOT units="km/s">-5.15270668863913</Y_DOT>
                        <Z_DOT units="km/s">2.1877701003151699</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-298T13:05:30.000Z</EPOCH>
                        <X units="km">4926.1568144469802</X>
                        <Y units="km">1067.0326123826501</Y>
                        <Z units="km">-4572.2507797469098</Z>
                        <X_DOT units="km/s">1.4008247619054499</X_DOT>
                        <Y_DOT units="km/s">6.8465917620430501</Y_DOT>
                        <Z_DOT units="km/s">3.1074368646313499</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-298T14:05:30.000Z</EPOCH>
                        <X units="km">-3993.7240267791699</X>
                        <Y units="km">-5468.3952271439002</Y>
                        <Z units="km">578.35880622265699</Z>
                        <X_DOT units="km/s">3.53762132515629</X_DOT>
                        <Y_DOT units="km/s">-3.2270883258161498</Y_DOT>
                        <Z_DOT units="km/s">-5.9830334177596098</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-298T15:05:30.000Z</EPOCH>
                        <X units="km">-21.024234749951599</X>
                        <Y units="km">5606.2530549564699</Y>
                        <Z units="km">3838.0899510322101</Z>
                        <X_DOT units="km/s">-5.7386690826288502</X_DOT>
                        <Y_DOT units="km/s">-2.8905912419708</Y_DOT>
                        <Z_DOT units="km/s">4.1734841294003298</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-298T16:05:30.000Z</EPOCH>
                        <X units="km">4058.19612090689</X>
                        <Y units="km">-1393.2151526340299</Y>
                        <Z units="km">-5281.7811428611003</Z>
                        <X_DOT units="km/s">3.4876872560020802</X_DOT>
                        <Y_DOT units="km/s">6.7456655229365703</Y_DOT>
                        <Z_DOT units="km/s">0.89820046453566005</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-298T17:05:30.000Z</EPOCH>
                        <X units="km">-4936.13715696074</X>
                        <Y units="km">-3894.4185297562399</Y>
                        <Z units="km">2572.2772434322001</Z>
                        <X_DOT units="km/s">1.47562874712785</X_DOT>
                        <Y_DOT units="km/s">-5.36599847552732</Y_DOT>
                        <Z_DOT units="km/s">-5.2706867290347699</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-298T18:05:30.000Z</EPOCH>
                        <X units="km">2004.63189225885</X>
                        <Y units="km">6139.4189556859501</Y>
                        <Z units="km">2120.4780408012998</Z>
                        <X_DOT units="km/s">-5.3103817673504397</X_DOT>
                        <Y_DOT units="km/s">-0.18358821738507</Y_DOT>
                        <Z_DOT units="km/s">5.5182969489471398</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-298T19:05:30.000Z</EPOCH>
                        <X units="km">2520.6452696445099</X>
                        <Y units="km">-3614.3428003480399</Y>
                        <Z units="km">-5184.52068020966</Z>
                        <X_DOT units="km/s">5.0289210768986203</X_DOT>
                        <Y_DOT units="km/s">5.5773372269932899</Y_DOT>
                        <Z_DOT units="km/s">-1.4474119069035001</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-298T20:05:30.000Z</EPOCH>
                        <X units="km">-5079.5144176323001</X>
                        <Y units="km">-1710.7447444956499</Y>
                        <Z units="km">4169.8049733665603</Z>
                        <X_DOT units="km/s">-0.85000887739714004</X_DOT>
                        <Y_DOT units="km/s">-6.6325547309111101</Y_DOT>
                        <Z_DOT units="km/s">-3.7472037753459899</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-298T21:05:30.000Z</EPOCH>
                        <X units="km">3724.03913516184</X>
                        <Y units="km">5690.2668862949604</Y>
                        <Z units="km">77.054796639888394</Z>
                        <X_DOT units="km/s">-4.0083722299174198</X_DOT>
                        <Y_DOT units="km/s">2.5315359087145</Y_DOT>
                        <Z_DOT units="km/s">6.01381310157642</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-298T22:05:30.000Z</EPOCH>
                        <X units="km">555.53295546715196</X>
                        <Y units="km">-5246.7551923077099</Y>
                        <Z units="km">-4294.2758422155302</Z>
                        <X_DOT units="km/s">5.77016696073711</X_DOT>
                        <Y_DOT units="km/s">3.53109890825221</Y_DOT>
                        <Z_DOT units="km/s">-3.5751533917802298</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-298T23:05:30.000Z</EPOCH>
                        <X units="km">-4391.9435989108997</X>
                        <Y units="km">730.33165013688802</Y>
                        <Z units="km">5126.0525559007101</Z>
                        <X_DOT units="km/s">-3.0610753256183698</X_DOT>
                        <Y_DOT units="km/s">-6.8307624636493696</Y_DOT>
                        <Z_DOT units="km/s">-1.6475575777471501</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-299T00:05:30.000Z</EPOCH>
                        <X units="km">4853.4542219839004</X>
                        <Y units="km">4337.7071853527896</Y>
                        <Z units="km">-1978.5036997986899</Z>
                        <X_DOT units="km/s">-2.0384887669675602</X_DOT>
                        <Y_DOT units="km/s">4.8199901392255198</Y_DOT>
                        <Z_DOT units="km/s">5.5856788181504102</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-299T01:05:30.000Z</EPOCH>
                        <X units="km">-1520.96335611925</X>
                        <Y units="km">-6032.7752487716998</Y>
                        <Z units="km">-2746.59127375649</Z>
                        <X_DOT units="km/s">5.5790795243323998</X_DOT>
                        <Y_DOT units="km/s">0.93518270766790002</Y_DOT>
                        <Z_DOT units="km/s">-5.15917433180591</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-299T02:05:30.000Z</EPOCH>
                        <X units="km">-2978.3168828000598</X>
                        <Y units="km">3035.4473303013501</Y>
                        <Z units="km">5293.3549047883498</Z>
                        <X_DOT units="km/s">-4.7931627729845401</X_DOT>
                        <Y_DOT units="km/s">-5.9380760587712302</Y_DOT>
                        <Z_DOT units="km/s">0.70360861905738004</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-299T03:05:30.000Z</EPOCH>
                        <X units="km">5202.94832772069</X>
                        <Y units="km">2306.13010211239</Y>
                        <Z units="km">-3730.1750480422402</Z>
                        <X_DOT units="km/s">0.28051679879417002</X_DOT>
                        <Y_DOT units="km/s">6.3197832396476903</Y_DOT>
                        <Z_DOT units="km/s">4.3024793580357104</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-299T04:05:30.000Z</EPOCH>
                        <X units="km">-3370.5834749825199</X>
                        <Y units="km">-5852.4226738911702</Y>
                        <Z units="km">-777.96083949624904</Z>
                        <X_DOT units="km/s">4.4743875476523396</X_DOT>
                        <Y_DOT units="km/s">-1.79464015509574</Y_DOT>
                        <Z_DOT units="km/s">-5.9537376269723099</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-299T05:05:30.000Z</EPOCH>
                        <X units="km">-1063.84196532488</X>
                        <Y units="km">4837.8980433982097</Y>
                        <Z units="km">4647.1675892707799</Z>
                        <X_DOT units="km/s">-5.7601272002819197</X_DOT>
                        <Y_DOT units="km/s">-4.1066305974582198</Y_DOT>
                        <Z_DOT units="km/s">2.94518706066826</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-299T06:05:30.000Z</EPOCH>
                        <X units="km">4710.4200626376996</X>
                        <Y units="km">-75.478045921795299</Y>
                        <Z units="km">-4910.4886964708503</Z>
                        <X_DOT units="km/s">2.5740080676463299</X_DOT>
                        <Y_DOT units="km/s">6.80249598903315</Y_DOT>
                        <Z_DOT units="km/s">2.3640589816034701</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-299T07:05:30.000Z</EPOCH>
                        <X units="km">-4689.7840377168004</X>
                        <Y units="km">-4739.8669308667904</Y>
                        <Z units="km">1310.06241587363</Z>
                        <X_DOT units="km/s">2.62458779839544</X_DOT>
                        <Y_DOT units="km/s">-4.2212584700281202</Y_DOT>
                        <Z_DOT units="km/s">-5.8331258371604102</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-299T08:05:30.000Z</EPOCH>
                        <X units="km">1046.3034343552899</X>
                        <Y units="km">5855.42705265736</Y>
                        <Z units="km">3285.99084056831</Z>
                        <X_DOT units="km/s">-5.7975581035897399</X_DOT>
                        <Y_DOT units="km/s">-1.63303316794117</Y_DOT>
                        <Z_DOT units="km/s">4.7349387266079299</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-299T09:05:30.000Z</EPOCH>
                        <X units="km">3447.59716550556</X>
                        <Y units="km">-2426.9936262831102</Y>
                        <Z units="km">-5341.0733104094097</Z>
                        <X_DOT units="km/s">4.4729040341407398</X_DOT>
                        <Y_DOT units="km/s">6.2020373424631501</Y_DOT>
                        <Z_DOT units="km/s">0.065892685317050004</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-299T10:05:30.000Z</EPOCH>
                        <X units="km">-5256.3303550862101</X>
                        <Y units="km">-2878.1974010037702</Y>
                        <Z units="km">3196.9956586594299</Z>
                        <X_DOT units="km/s">0.32359807732010998</X_DOT>
                        <Y_DOT units="km/s">-5.9559974932076596</Y_DOT>
                        <Z_DOT units="km/s">-4.8145122380794598</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-299T11:05:30.000Z</EPOCH>
                        <X units="km">3008.2352095915699</X>
                        <Y units="km">5929.8849446295599</Y>
                        <Z units="km">1419.80881737306</Z>
                        <X_DOT units="km/s">-4.8881931053511298</X_DOT>
                        <Y_DOT units="km/s">1.0804747203918399</Y_DOT>
                        <Z_DOT units="km/s">5.7969165853987796</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-299T12:05:30.000Z</EPOCH>
                        <X units="km">1612.05679635756</X>
                        <Y units="km">-4373.6870029973197</Y>
                        <Z units="km">-4955.6188297787203</Z>
                        <X_DOT units="km/s">5.6665212044518301</X_DOT>
                        <Y_DOT units="km/s">4.62329095370999</Y_DOT>
                        <Z_DOT units="km/s">-2.2424404245004701</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-299T13:05:30.000Z</EPOCH>
                        <X units="km">-4969.7085591302402</X>
                        <Y units="km">-573.08946575158495</Y>
                        <Z units="km">4591.2702539417396</Z>
                        <X_DOT units="km/s">-2.0529440988766599</X_DOT>
                        <Y_DOT units="km/s">-6.7233415694085403</Y_DOT>
                        <Z_DOT units="km/s">-3.0553999200182602</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-299T14:05:30.000Z</EPOCH>
                        <X units="km">4499.3169241133</X>
                        <Y units="km">5058.1665634208703</Y>
                        <Z units="km">-663.78161556976204</Z>
                        <X_DOT units="km/s">-3.1740048411122799</X_DOT>
                        <Y_DOT units="km/s">3.59660567570833</Y_DOT>
                        <Z_DOT units="km/s">5.96754268303581</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-299T15:05:30.000Z</EPOCH>
                        <X units="km">-503.89008238667299</X>
                        <Y units="km">-5610.3482087677603</Y>
                        <Z units="km">-3812.4645092397</Z>
                        <X_DOT units="km/s">5.9545446078934097</X_DOT>
                        <Y_DOT units="km/s">2.3205041148066901</Y_DOT>
                        <Z_DOT units="km/s">-4.2112275765655802</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-299T16:05:30.000Z</EPOCH>
                        <X units="km">-3869.90023891905</X>
                        <Y units="km">1804.21248198935</Y>
                        <Z units="km">5278.9651241832298</Z>
                        <X_DOT units="km/s">-4.11746293289701</X_DOT>
                        <Y_DOT units="km/s">-6.41078107583456</Y_DOT>
                        <Z_DOT units="km/s">-0.82816023380879</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-299T17:05:30.000Z</EPOCH>
                        <X units="km">5274.6028725222304</X>
                        <Y units="km">3386.8940292041498</Y>
                        <Z units="km">-2646.3259790577499</Z>
                        <X_DOT units="km/s">-0.92745749838341995</X_DOT>
                        <Y_DOT units="km/s">5.51633926876295</Y_DOT>
                        <Z_DOT units="km/s">5.2223736510651797</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-299T18:05:30.000Z</EPOCH>
                        <X units="km">-2560.1343912955699</X>
                        <Y units="km">-5944.1389082473997</Y>
                        <Z units="km">-2085.7704341219301</Z>
                        <X_DOT units="km/s">5.2779963654392796</X_DOT>
                        <Y_DOT units="km/s">-0.33777855562734999</Y_DOT>
                        <Z_DOT units="km/s">-5.5385634853195302</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-299T19:05:30.000Z</EPOCH>
                        <X units="km">-2127.9626809236802</X>
                        <Y units="km">3873.8163355312099</Y>
                        <Z units="km">5155.2972720411899</Z>
                        <X_DOT units="km/s">-5.5327986154686597</X_DOT>
                        <Y_DOT units="km/s">-5.0782592735390004</Y_DOT>
                        <Z_DOT units="km/s">1.5249739053867399</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-299T20:05:30.000Z</EPOCH>
                        <X units="km">5201.7174186319098</X>
                        <Y units="km">1190.9726674308999</Y>
                        <Z units="km">-4222.8538657469799</Z>
                        <X_DOT units="km/s">1.4883591249574299</X_DOT>
                        <Y_DOT units="km/s">6.5387501125484899</Y_DOT>
                        <Z_DOT units="km/s">3.6794603542768698</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-299T21:05:30.000Z</EPOCH>
                        <X units="km">-4222.0462274342499</X>
                        <Y units="km">-5326.8213878145798</Y>
                        <Z units="km">-38.221032563845696</Z>
                        <X_DOT units="km/s">3.7330229335124501</X_DOT>
                        <Y_DOT units="km/s">-2.9262695876003302</Y_DOT>
                        <Z_DOT units="km/s">-6.0173872277255001</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-299T22:05:30.000Z</EPOCH>
                        <X units="km">-20.376293065284099</X>
                        <Y units="km">5308.0680222309502</Y>
                        <Z units="km">4239.2859500941204</Z>
                        <X_DOT units="km/s">-6.0623826847461899</X_DOT>
                        <Y_DOT units="km/s">-2.9454498467032999</Y_DOT>
                        <Z_DOT units="km/s">3.6445429349761498</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-299T23:05:30.000Z</EPOCH>
                        <X units="km">4284.8051371970296</X>
                        <Y units="km">-1176.33169759922</Y>
                        <Z units="km">-5153.8966925135701</Z>
                        <X_DOT units="km/s">3.6857294441095498</X_DOT>
                        <Y_DOT units="km/s">6.5123545495023203</Y_DOT>
                        <Z_DOT units="km/s">1.57640103418261</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-300T00:05:30.000Z</EPOCH>
                        <X units="km">-5213.2917286524098</X>
                        <Y units="km">-3863.0712274750699</Y>
                        <Z units="km">2015.14288262591</Z>
                        <X_DOT units="km/s">1.56103055817381</X_DOT>
                        <Y_DOT units="km/s">-5.0273376453598901</Y_DOT>
                        <Z_DOT units="km/s">-5.5706868809905696</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-300T01:05:30.000Z</EPOCH>
                        <X units="km">2112.3242700257401</X>
                        <Y units="km">5881.6331856576899</Y>
                        <Z units="km">2671.75400159227</Z>
                        <X_DOT units="km/s">-5.6108692674151204</X_DOT>
                        <Y_DOT units="km/s">-0.36059131663541</Y_DOT>
                        <Z_DOT units="km/s">5.20390051620232</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-300T02:05:30.000Z</EPOCH>
                        <X units="km">2665.6180468617399</X>
                        <Y units="km">-3335.59189264516</Y>
                        <Z units="km">-5297.5696296550605</Z>
                        <X_DOT units="km/s">5.3078295889273299</X_DOT>
                        <Y_DOT units="km/s">5.4523075208483798</Y_DOT>
                        <Z_DOT units="km/s">-0.76562226876497996</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-300T03:05:30.000Z</EPOCH>
                        <X units="km">-5365.1781769867303</X>
                        <Y units="km">-1794.60409367743</Y>
                        <Z units="km">3757.6612364748298</Z>
                        <X_DOT units="km/s">-0.88739492336863002</X_DOT>
                        <Y_DOT units="km/s">-6.3056924251589601</Y_DOT>
                        <Z_DOT units="km/s">-4.26661241255609</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-300T04:05:30.000Z</EPOCH>
                        <X units="km">3922.9032582857499</X>
                        <Y units="km">5510.7399082933798</Y>
                        <Z units="km">694.42032402637199</Z>
                        <X_DOT units="km/s">-4.2428551250647599</X_DOT>
                        <Y_DOT units="km/s">2.2579362175457001</Y_DOT>
                        <Z_DOT units="km/s">5.9630167289854397</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-300T05:05:30.000Z</EPOCH>
                        <X units="km">599.63699619100305</X>
                        <Y units="km">-4946.0371192062703</Y>
                        <Z units="km">-4632.0815611378803</Z>
                        <X_DOT units="km/s">6.0898917773854402</X_DOT>
                        <Y_DOT units="km/s">3.5347964265960901</Y_DOT>
                        <Z_DOT units="km/s">-2.9917902154321001</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-300T06:05:30.000Z</EPOCH>
                        <X units="km">-4646.1988135766796</X>
                        <Y units="km">542.68978422991597</Y>
                        <Z units="km">4921.6885583250296</Z>
                        <X_DOT units="km/s">-3.21497501324676</X_DOT>
                        <Y_DOT units="km/s">-6.5637124505461104</Y_DOT>
                        <Z_DOT units="km/s">-2.3076181554184698</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-300T07:05:30.000Z</EPOCH>
                        <X units="km">5116.2413396102702</X>
                        <Y units="km">4262.6916201691902</Y>
                        <Z units="km">-1390.1141931258701</Z>
                        <X_DOT units="km/s">-2.17293332017399</X_DOT>
                        <Y_DOT units="km/s">4.4915631557219502</Y_DOT>
                        <Z_DOT units="km/s">5.8058208976798502</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-300T08:05:30.000Z</EPOCH>
                        <X units="km">-1585.2378550215101</X>
                        <Y units="km">-5755.5704751916901</Y>
                        <Z units="km">-3258.2512526714399</Z>
                        <X_DOT units="km/s">5.8956919486588104</X_DOT>
                        <Y_DOT units="km/s">1.06664280387169</Y_DOT>
                        <Z_DOT units="km/s">-4.7648232855371697</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-300T09:05:30.000Z</EPOCH>
                        <X units="km">-3163.2061828205301</X>
                        <Y units="km">2773.8923416487701</Y>
                        <Z units="km">5329.25381273932</Z>
                        <X_DOT units="km/s">-5.0442725820467</X_DOT>
                        <Y_DOT units="km/s">-5.7696396677294102</Y_DOT>
                        <Z_DOT units="km/s">0.0058620837108400003</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-300T10:05:30.000Z</EPOCH>
                        <X units="km">5492.0741841347999</X>
                        <Y units="km">2345.3326959338801</Y>
                        <Z units="km">-3261.8448396170102</Z>
                        <X_DOT units="km/s">0.26748299143394</X_DOT>
                        <Y_DOT units="km/s">5.9847998506606004</Y_DOT>
                        <Z_DOT units="km/s">4.7594128608600901</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-300T11:05:30.000Z</EPOCH>
                        <X units="km">-3535.6109909567599</X>
                        <Y units="km">-5639.3780101375496</Y>
                        <Z units="km">-1384.89950620481</Z>
                        <X_DOT units="km/s">4.7422252529638103</X_DOT>
                        <Y_DOT units="km/s">-1.55505937721316</Y_DOT>
                        <Z_DOT units="km/s">-5.8111292763036104</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-300T12:05:30.000Z</EPOCH>
                        <X units="km">-1152.1158565687599</X>
                        <Y units="km">4539.8043756978695</Y>
                        <Z units="km">4918.0994674386902</Z>
                        <X_DOT units="km/s">-6.0711726203305298</X_DOT>
                        <Y_DOT units="km/s">-4.06098554038459</Y_DOT>
                        <Z_DOT units="km/s">2.3165423155593801</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-300T13:05:30.000Z</EPOCH>
                        <X units="km">4983.1916256311197</X>
                        <Y units="km">72.635952434201798</Y>
                        <Z units="km">-4633.54383313976</Z>
                        <X_DOT units="km/s">2.6834837290159301</X_DOT>
                        <Y_DOT units="km/s">6.5090509120725599</Y_DOT>
                        <Z_DOT units="km/s">2.9878973030699698</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-300T14:05:30.000Z</EPOCH>
                        <X units="km">-4931.4585858734499</X>
                        <Y units="km">-4623.2359496340096</Y>
                        <Z units="km">700.73580716877495</Z>
                        <X_DOT units="km/s">2.8049389279133798</X_DOT>
                        <Y_DOT units="km/s">-3.9083343935774</Y_DOT>
                        <Z_DOT units="km/s">-5.9653493876030499</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-300T15:05:30.000Z</EPOCH>
                        <X units="km">1065.3179661459701</X>
                        <Y units="km">5563.8632076889398</Y>
                        <Z units="km">3751.5787786106398</Z>
                        <X_DOT units="km/s">-6.1240708903929901</X_DOT>
                        <Y_DOT units="km/s">-1.71919779638055</Y_DOT>
                        <Z_DOT units="km/s">4.2710940284978598</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-300T16:05:30.000Z</EPOCH>
                        <X units="km">3665.33466638044</X>
                        <Y units="km">-2191.81135887235</Y>
                        <Z units="km">-5297.6145996243904</Z>
                        <X_DOT units="km/s">4.6884831598646199</X_DOT>
                        <Y_DOT units="km/s">5.9929851898567597</Y_DOT>
                        <Z_DOT units="km/s">0.76199674697747999</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-300T17:05:30.000Z</EPOCH>
                        <X units="km">-5540.82333549748</X>
                        <Y units="km">-2876.1567251792299</Y>
                        <Z units="km">2678.2340689284902</Z>
                        <X_DOT units="km/s">0.39109833684973</X_DOT>
                        <Y_DOT units="km/s">-5.6160876032710201</Y_DOT>
                        <Z_DOT units="km/s">-5.2018443306210997</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-300T18:05:30.000Z</EPOCH>
                        <X units="km">3133.1185291298302</X>
                        <Y units="km">5688.7041827079502</Y>
                        <Z units="km">2008.4330331014801</Z>
                        <X_DOT units="km/s">-5.1849240966174301</X_DOT>
                        <Y_DOT units="km/s">0.87692063149506005</Y_DOT>
                        <Z_DOT units="km/s">5.5703098566100104</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-300T19:05:30.000Z</EPOCH>
                        <X units="km">1744.23150886586</X>
                        <Y units="km">-4086.3564408848501</Y>
                        <Z units="km">-5152.8184690759299</Z>
                        <X_DOT units="km/s">5.9575976770315302</X_DOT>
                        <Y_DOT units="km/s">4.5288583087957797</Y_DOT>
                        <Z_DOT units="km/s">-1.57925376957885</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-300T20:05:30.000Z</EPOCH>
                        <X units="km">-5257.1485024639396</X>
                        <Y units="km">-683.90888672013295</Y>
                        <Z units="km">4243.81672105085</Z>
                        <X_DOT units="km/s">-2.11013143719686</X_DOT>
                        <Y_DOT units="km/s">-6.4080840705047803</Y_DOT>
                        <Z_DOT units="km/s">-3.6381551663035601</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-300T21:05:30.000Z</EPOCH>
                        <X units="km">4714.3179263977399</X>
                        <Y units="km">4901.94982758683</Y>
                        <Z units="km">-43.488311881195798</Z>
                        <X_DOT units="km/s">-3.3963199662292798</X_DOT>
                        <Y_DOT units="km/s">3.3083006733925999</Y_DOT>
                        <Z_DOT units="km/s">6.0132231574572801</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-300T22:05:30.000Z</EPOCH>
                        <X units="km">-478.40358073095501</X>
                        <Y units="km">-5313.2723630566998</Y>
                        <Z units="km">-4220.4854747998297</Z>
                        <X_DOT units="km/s">6.2806639246264497</X_DOT>
                        <Y_DOT units="km/s">2.3541890862021599</Y_DOT>
                        <Z_DOT units="km/s">-3.6830512167818501</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-300T23:05:30.000Z</EPOCH>
                        <X units="km">-4117.5207398263801</X>
                        <Y units="km">1597.61362276457</Y>
                        <Z units="km">5156.9641667220503</Z>
                        <X_DOT units="km/s">-4.2928960449052997</X_DOT>
                        <Y_DOT units="km/s">-6.1654081580146602</Y_DOT>
                        <Z_DOT units="km/s">-1.5162068420254899</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-301T00:08:32.000Z</EPOCH>
                        <X units="km">5243.5782249146396</X>
                        <Y units="km">4205.3486205773197</Y>
                        <Z units="km">-1044.8830802888999</Z>
                        <X_DOT units="km/s">-2.2915024702433402</X_DOT>
                        <Y_DOT units="km/s">4.3115788358414298</Y_DOT>
                        <Z_DOT units="km/s">5.8969992323069196</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-301T01:08:32.000Z</EPOCH>
                        <X units="km">-1578.81159224673</X>
                        <Y units="km">-5594.1418496224296</Y>
                        <Z units="km">-3531.7801944073799</Z>
                        <X_DOT units="km/s">6.0812126954983503</X_DOT>
                        <Y_DOT units="km/s">1.1246848214332701</Y_DOT>
                        <Z_DOT units="km/s">-4.5101813201784102</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-301T02:08:32.000Z</EPOCH>
                        <X units="km">-3299.9190435185201</X>
                        <Y units="km">2633.1646147433598</Y>
                        <Z units="km">5317.6661474186803</Z>
                        <X_DOT units="km/s">-5.1508450321948001</X_DOT>
                        <Y_DOT units="km/s">-5.6608820562275799</Y_DOT>
                        <Z_DOT units="km/s">-0.39506743628914998</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-301T03:08:32.000Z</EPOCH>
                        <X units="km">5649.7144684576697</X>
                        <Y units="km">2353.0343983184098</Y>
                        <Z units="km">-2972.9907904737402</Z>
                        <X_DOT units="km/s">0.21016715226065</X_DOT>
                        <Y_DOT units="km/s">5.7947162574603102</Y_DOT>
                        <Z_DOT units="km/s">4.9935274502128602</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-301T04:08:32.000Z</EPOCH>
                        <X units="km">-3590.7670004690799</X>
                        <Y units="km">-5510.1094629110003</Y>
                        <Z units="km">-1725.09089577246</Z>
                        <X_DOT units="km/s">4.9190196335579204</X_DOT>
                        <Y_DOT units="km/s">-1.4316045287400401</Y_DOT>
                        <Z_DOT units="km/s">-5.6933738125879003</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-301T05:08:32.000Z</EPOCH>
                        <X units="km">-1245.0109289639499</X>
                        <Y units="km">4373.6604994479803</Y>
                        <Z units="km">5043.9765924510803</Z>
                        <X_DOT units="km/s">-6.2283987221836101</X_DOT>
                        <Y_DOT units="km/s">-4.0201083200883501</Y_DOT>
                        <Z_DOT units="km/s">1.94034585223984</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-301T06:08:32.000Z</EPOCH>
                        <X units="km">5149.5722004273202</X>
                        <Y units="km">142.18474167658599</Y>
                        <Z units="km">-4445.9980690673901</Z>
                        <X_DOT units="km/s">2.6976749428114699</X_DOT>
                        <Y_DOT units="km/s">6.3366416501595797</Y_DOT>
                        <Z_DOT units="km/s">3.3279037724109899</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-301T07:08:32.000Z</EPOCH>
                        <X units="km">-5042.1793733969398</X>
                        <Y units="km">-4544.1000334643004</Y>
                        <Z units="km">346.43851997479499</Z>
                        <X_DOT units="km/s">2.94683785751984</X_DOT>
                        <Y_DOT units="km/s">-3.7397567253549102</Y_DOT>
                        <Z_DOT units="km/s">-6.0040264763121103</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-301T08:08:32.000Z</EPOCH>
                        <X units="km">1033.2569902284599</X>
                        <Y units="km">5397.3903302039498</Y>
                        <Z units="km">3994.94252315624</Z>
                        <X_DOT units="km/s">-6.3096010608395501</X_DOT>
                        <Y_DOT units="km/s">-1.74923162838866</Y_DOT>
                        <Z_DOT units="km/s">3.97903745861429</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-301T09:08:32.000Z</EPOCH>
                        <X units="km">3815.4501506102001</X>
                        <Y units="km">-2070.2740611130498</Y>
                        <Z units="km">-5240.2764428217997</Z>
                        <X_DOT units="km/s">4.7723722122610104</X_DOT>
                        <Y_DOT units="km/s">5.8622554940741596</Y_DOT>
                        <Z_DOT units="km/s">1.15635560412177</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-301T10:08:32.000Z</EPOCH>
                        <X units="km">-5691.1358117429099</X>
                        <Y units="km">-2857.8458018984102</Y>
                        <Z units="km">2365.1410532425598</Z>
                        <X_DOT units="km/s">0.47541471465197999</X_DOT>
                        <Y_DOT units="km/s">-5.4274773480472396</Y_DOT>
                        <Z_DOT units="km/s">-5.3916611809535304</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-301T11:08:32.000Z</EPOCH>
                        <X units="km">3165.1748123401399</X>
                        <Y units="km">5544.9567034563297</Y>
                        <Z units="km">2333.0099898312601</Z>
                        <X_DOT units="km/s">-5.3709145555461699</X_DOT>
                        <Y_DOT units="km/s">0.77867851191172999</Y_DOT>
                        <Z_DOT units="km/s">5.40617418809755</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-301T12:08:32.000Z</EPOCH>
                        <X units="km">1855.8757016653799</X>
                        <Y units="km">-3930.3010320455701</Y>
                        <Z units="km">-5234.31688991807</Z>
                        <X_DOT units="km/s">6.0989022302906104</X_DOT>
                        <Y_DOT units="km/s">4.4592115741937697</Y_DOT>
                        <Z_DOT units="km/s">-1.1901223253747899</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-301T13:08:32.000Z</EPOCH>
                        <X units="km">-5425.0187546549896</X>
                        <Y units="km">-730.40097116711797</Y>
                        <Z units="km">4019.2528898789401</Z>
                        <X_DOT units="km/s">-2.0950683222419899</X_DOT>
                        <Y_DOT units="km/s">-6.2260847616414399</Y_DOT>
                        <Z_DOT units="km/s">-3.9498435655194601</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-301T14:08:32.000Z</EPOCH>
                        <X units="km">4805.2435156515603</X>
                        <Y units="km">4802.4323276902196</Y>
                        <Z units="km">313.217465424843</Z>
                        <X_DOT units="km/s">-3.5571190759164302</X_DOT>
                        <Y_DOT units="km/s">3.1558100269512201</Y_DOT>
                        <Z_DOT units="km/s">6.0026982328044598</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-301T15:08:32.000Z</EPOCH>
                        <X units="km">-420.11006279785101</X>
                        <Y units="km">-5145.86501557059</Y>
                        <Z units="km">-4429.0521149425804</Z>
                        <X_DOT units="km/s">6.4591383445428399</X_DOT>
                        <Y_DOT units="km/s">2.35654576978455</Y_DOT>
                        <Z_DOT units="km/s">-3.3575089042666502</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-301T16:08:32.000Z</EPOCH>
                        <X units="km">-4279.6835091538996</X>
                        <Y units="km">1493.5045716027701</Y>
                        <Z units="km">5055.1629363621996</Z>
                        <X_DOT units="km/s">-4.3492510899649899</X_DOT>
                        <Y_DOT units="km/s">-6.0173666778644197</Y_DOT>
                        <Z_DOT units="km/s">-1.9021139537757901</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-301T17:08:32.000Z</EPOCH>
                        <X units="km">5686.1710884087597</X>
                        <Y units="km">3296.9118746014101</Y>
                        <Z units="km">-1755.4200867141601</Z>
                        <X_DOT units="km/s">-1.15400033010243</X_DOT>
                        <Y_DOT units="km/s">5.0020968517334801</Y_DOT>
                        <Z_DOT units="km/s">5.6779591295539298</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-301T18:08:32.000Z</EPOCH>
                        <X units="km">-2649.2089964009601</X>
                        <Y units="km">-5526.8948895160902</Y>
                        <Z units="km">-2946.9130030985998</Z>
                        <X_DOT units="km/s">5.7841428939500998</X_DOT>
                        <Y_DOT units="km/s">-0.10605481285938</Y_DOT>
                        <Z_DOT units="km/s">-5.01485561664445</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-301T19:08:32.000Z</EPOCH>
                        <X units="km">-2432.8495707553402</X>
                        <Y units="km">3455.8526464739102</Y>
                        <Z units="km">5314.5277732876002</Z>
                        <X_DOT units="km/s">-5.9212072787092103</X_DOT>
                        <Y_DOT units="km/s">-4.8452495549987997</Y_DOT>
                        <Z_DOT units="km/s">0.43596412523437</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-301T20:09:00.000Z</EPOCH>
                        <X units="km">5697.5608926545401</X>
                        <Y units="km">1446.2272925781899</Y>
                        <Z units="km">-3427.4225435364101</Z>
                        <X_DOT units="km/s">1.25160235572726</X_DOT>
                        <Y_DOT units="km/s">5.9781593094088503</Y_DOT>
                        <Z_DOT units="km/s">4.608167174948</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-301T21:09:00.000Z</EPOCH>
                        <X units="km">-4354.4304184624498</X>
                        <Y units="km">-5086.6687417091398</Y>
                        <Z units="km">-1177.00281419012</Z>
                        <X_DOT units="km/s">4.3247708281309798</X_DOT>
                        <Y_DOT units="km/s">-2.3542760847456199</Y_DOT>
                        <Z_DOT units="km/s">-5.8679081683372898</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-301T22:09:00.000Z</EPOCH>
                        <X units="km">-358.84441319209799</X>
                        <Y units="km">4760.1750423216299</Y>
                        <Z units="km">4831.2467970059797</Z>
                        <X_DOT units="km/s">-6.54292349900701</X_DOT>
                        <Y_DOT units="km/s">-3.0776247747206402</Y_DOT>
                        <Z_DOT units="km/s">2.5362930712039899</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-301T23:09:00.000Z</EPOCH>
                        <X units="km">4828.4147135140402</X>
                        <Y units="km">-754.51790949298902</Y>
                        <Z units="km">-4735.1415452617903</Z>
                        <X_DOT units="km/s">3.6770784787963602</X_DOT>
                        <Y_DOT units="km/s">6.1046415713806397</Y_DOT>
                        <Z_DOT units="km/s">2.7765450505829299</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-302T00:09:00.000Z</EPOCH>
                        <X units="km">-5536.6583991494399</X>
                        <Y units="km">-3833.6048419902299</Y>
                        <Z units="km">912.04227571863998</Z>
                        <X_DOT units="km/s">2.05924159630244</X_DOT>
                        <Y_DOT units="km/s">-4.3989088177117903</Y_DOT>
                        <Z_DOT units="km/s">-5.9277387159312198</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-302T01:09:00.000Z</EPOCH>
                        <X units="km">1957.5637098904399</X>
                        <Y units="km">5422.4477707701599</Y>
                        <Z units="km">3596.53092759531</Z>
                        <X_DOT units="km/s">-6.2053855078709796</X_DOT>
                        <Y_DOT units="km/s">-0.71461145134943005</Y_DOT>
                        <Z_DOT units="km/s">4.4366241680011704</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-302T02:09:00.000Z</EPOCH>
                        <X units="km">3177.4728826128899</X>
                        <Y units="km">-2811.6237174376201</Y>
                        <Z units="km">-5319.3791223794597</Z>
                        <X_DOT units="km/s">5.5312859214858703</X_DOT>
                        <Y_DOT units="km/s">5.2549221888585702</Y_DOT>
                        <Z_DOT units="km/s">0.52398146805872003</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-302T03:09:00.000Z</EPOCH>
                        <X units="km">-5835.6803348724397</X>
                        <Y units="km">-1977.1350428670801</Y>
                        <Z units="km">2860.1568966434502</Z>
                        <X_DOT units="km/s">-0.55995627115047997</X_DOT>
                        <Y_DOT units="km/s">-5.7160072935894402</Y_DOT>
                        <Z_DOT units="km/s">-5.0758304918995698</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-302T04:09:00.000Z</EPOCH>
                        <X units="km">3978.4149079702602</X>
                        <Y units="km">5206.9472139236304</Y>
                        <Z units="km">1810.30854243511</Z>
                        <X_DOT units="km/s">-4.8652795591707498</X_DOT>
                        <Y_DOT units="km/s">1.7387221002939599</Y_DOT>
                        <Z_DOT units="km/s">5.6551984695267796</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-302T05:09:00.000Z</EPOCH>
                        <X units="km">1003.5040290115199</X>
                        <Y units="km">-4398.9673326409402</Y>
                        <Z units="km">-5091.7870382745996</Z>
                        <X_DOT units="km/s">6.5164092174399704</X_DOT>
                        <Y_DOT units="km/s">3.5743811604615701</Y_DOT>
                        <Z_DOT units="km/s">-1.80815527601801</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-302T06:09:00.000Z</EPOCH>
                        <X units="km">-5196.2142158369898</X>
                        <Y units="km">179.28525826668499</Y>
                        <Z units="km">4368.3834193121002</Z>
                        <X_DOT units="km/s">-3.1116533335382499</X_DOT>
                        <Y_DOT units="km/s">-6.0996306753318796</Y_DOT>
                        <Z_DOT units="km/s">-3.4438693333092201</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-302T07:09:00.000Z</EPOCH>
                        <X units="km">5378.1323401994296</X>
                        <Y units="km">4156.14905296297</Y>
                        <Z units="km">-254.913044168216</Z>
                        <X_DOT units="km/s">-2.7294804222100399</X_DOT>
                        <Y_DOT units="km/s">3.8878634112381198</Y_DOT>
                        <Z_DOT units="km/s">6.0053524588780096</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-302T08:09:00.000Z</EPOCH>
                        <X units="km">-1351.3819453425101</X>
                        <Y units="km">-5266.5131038040299</Y>
                        <Z units="km">-4086.8162084206801</Z>
                        <X_DOT units="km/s">6.46691916655627</X_DOT>
                        <Y_DOT units="km/s">1.3358048611816</Y_DOT>
                        <Z_DOT units="km/s">-3.86803872759576</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-302T09:09:00.000Z</EPOCH>
                        <X units="km">-3712.1897907224702</X>
                        <Y units="km">2285.3048065011499</Y>
                        <Z units="km">5205.5845852209404</Z>
                        <X_DOT units="km/s">-5.1838316621524498</X_DOT>
                        <Y_DOT units="km/s">-5.4971771167804704</Y_DOT>
                        <Z_DOT units="km/s">-1.28335538871633</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-302T10:09:00.000Z</EPOCH>
                        <X units="km">5924.1834181092599</X>
                        <Y units="km">2448.6020874249598</Y>
                        <Z units="km">-2280.5626870763399</Z>
                        <X_DOT units="km/s">-0.13911332422582001</X_DOT>
                        <Y_DOT units="km/s">5.3866647978823803</Y_DOT>
                        <Z_DOT units="km/s">5.4349293498073603</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-302T11:09:00.000Z</EPOCH>
                        <X units="km">-3509.5796761493598</X>
                        <Y units="km">-5280.4481222107997</Y>
                        <Z units="km">-2456.61411443214</Z>
                        <X_DOT units="km/s">5.3778466293193397</X_DOT>
                        <Y_DOT units="km/s">-1.0982598641836601</Y_DOT>
                        <Z_DOT units="km/s">-5.3399947581982401</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-302T12:09:00.000Z</EPOCH>
                        <X units="km">-1618.7273801588101</X>
                        <Y units="km">4000.2223555017199</Y>
                        <Z units="km">5243.1769190546502</Z>
                        <X_DOT units="km/s">-6.4367077995704003</X_DOT>
                        <Y_DOT units="km/s">-4.0174803667403802</Y_DOT>
                        <Z_DOT units="km/s">1.07162077009111</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-302T13:09:00.000Z</EPOCH>
                        <X units="km">5524.0173692948802</X>
                        <Y units="km">366.436596365534</Y>
                        <Z units="km">-3956.5066032041</Z>
                        <X_DOT units="km/s">2.4900796389720501</X_DOT>
                        <Y_DOT units="km/s">6.0037531823851804</Y_DOT>
                        <Z_DOT units="km/s">4.03444770332018</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-302T14:09:00.000Z</EPOCH>
                        <X units="km">-5121.8967728707003</X>
                        <Y units="km">-4446.0548193074301</Y>
                        <Z units="km">-449.947232570886</Z>
                        <X_DOT units="km/s">3.4118178563658401</X_DOT>
                        <Y_DOT units="km/s">-3.3354701334597898</Y_DOT>
                        <Z_DOT units="km/s">-5.9948628267267399</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-302T15:09:00.000Z</EPOCH>
                        <X units="km">752.63143430363903</X>
                        <Y units="km">5054.1519567066698</Y>
                        <Z units="km">4475.8789772549198</Z>
                        <X_DOT units="km/s">-6.6656235020209698</X_DOT>
                        <Y_DOT units="km/s">-1.90729563858354</Y_DOT>
                        <Z_DOT units="km/s">3.2617322187122801</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-302T16:09:00.000Z</EPOCH>
                        <X units="km">4235.9495317891697</X>
                        <Y units="km">-1753.75043912158</Y>
                        <Z units="km">-5028.3779040645904</Z>
                        <X_DOT units="km/s">4.7395186993382596</X_DOT>
                        <Y_DOT units="km/s">5.6519617612508002</Y_DOT>
                        <Z_DOT units="km/s">2.0199207292567101</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-302T17:09:00.000Z</EPOCH>
                        <X units="km">-5923.6675290113499</X>
                        <Y units="km">-2904.2924851466901</Y>
                        <Z units="km">1625.2208156854199</Z>
                        <X_DOT units="km/s">0.87737321840960003</X_DOT>
                        <Y_DOT units="km/s">-5.0147933410126502</Y_DOT>
                        <Z_DOT units="km/s">-5.72933821568878</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-302T18:09:00.000Z</EPOCH>
                        <X units="km">3023.2677684718401</X>
                        <Y units="km">5283.5938844202301</Y>
                        <Z units="km">3021.88923493025</Z>
                        <X_DOT units="km/s">-5.82531008337779</X_DOT>
                        <Y_DOT units="km/s">0.48840384997186997</Y_DOT>
                        <Z_DOT units="km/s">4.9515830119642699</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-302T19:09:00.000Z</EPOCH>
                        <X units="km">2260.3248633473299</X>
                        <Y units="km">-3570.85466818843</Y>
                        <Z units="km">-5332.42236565854</Z>
                        <X_DOT units="km/s">6.2484217389337697</X_DOT>
                        <Y_DOT units="km/s">4.3993197790174401</Y_DOT>
                        <Z_DOT units="km/s">-0.30072674792124998</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-302T20:09:00.000Z</EPOCH>
                        <X units="km">-5778.8272925644696</X>
                        <Y units="km">-909.27956627138099</Y>
                        <Z units="km">3451.2139441251802</Z>
                        <X_DOT units="km/s">-1.8211508969133201</X_DOT>
                        <Y_DOT units="km/s">-5.8683504625446696</Y_DOT>
                        <Z_DOT units="km/s">-4.5823761413688704</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-302T21:09:00.000Z</EPOCH>
                        <X units="km">4827.9001577444096</X>
                        <Y units="km">4659.1674750505199</Y>
                        <Z units="km">1103.4940665659301</Z>
                        <X_DOT units="km/s">-4.0411610038185604</X_DOT>
                        <Y_DOT units="km/s">2.7811857654317702</Y_DOT>
                        <Z_DOT units="km/s">5.8817819968028804</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-302T22:09:00.000Z</EPOCH>
                        <X units="km">-93.820812075852601</X>
                        <Y units="km">-4796.8202247506297</Y>
                        <Z units="km">-4822.8104041289098</Z>
                        <X_DOT units="km/s">6.7723220792486201</X_DOT>
                        <Y_DOT units="km/s">2.45350696273213</Y_DOT>
                        <Z_DOT units="km/s">-2.57730510321035</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-302T23:09:00.000Z</EPOCH>
                        <X units="km">-4702.4788700970903</X>
                        <Y units="km">1211.13117484543</Y>
                        <Z units="km">4746.4472080272199</Z>
                        <X_DOT units="km/s">-4.2473498415781599</X_DOT>
                        <Y_DOT units="km/s">-5.7653371960108499</Y_DOT>
                        <Z_DOT units="km/s">-2.7321880417698199</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-303T00:09:00.000Z</EPOCH>
                        <X units="km">5871.5636070542896</X>
                        <Y units="km">3290.5092900909599</Y>
                        <Z units="km">-984.00816830164501</Z>
                        <X_DOT units="km/s">-1.5948786957925101</X_DOT>
                        <Y_DOT units="km/s">4.5996704807721898</Y_DOT>
                        <Z_DOT units="km/s">5.9089445504999603</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-303T01:09:00.000Z</EPOCH>
                        <X units="km">-2451.23166749251</X>
                        <Y units="km">-5239.7408239143897</Y>
                        <Z units="km">-3576.6131168768902</Z>
                        <X_DOT units="km/s">6.2172718154343602</X_DOT>
                        <Y_DOT units="km/s">0.13150758562437001</Y_DOT>
                        <Z_DOT units="km/s">-4.4632718771840896</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-303T02:09:30.000Z</EPOCH>
                        <X units="km">-3040.7760684733598</X>
                        <Y units="km">2969.3312985881098</Y>
                        <Z units="km">5295.3203467650201</Z>
                        <X_DOT units="km/s">-5.8959528677827997</X_DOT>
                        <Y_DOT units="km/s">-4.8499199832999702</Y_DOT>
                        <Z_DOT units="km/s">-0.66739139078520004</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-303T03:09:30.000Z</EPOCH>
                        <X units="km">6012.45302229769</X>
                        <Y units="km">1576.08497745313</Y>
                        <Z units="km">-2767.1842238865802</Z>
                        <X_DOT units="km/s">0.89398881701958</X_DOT>
                        <Y_DOT units="km/s">5.5991545309149897</Y_DOT>
                        <Z_DOT units="km/s">5.1397594085667997</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-303T04:09:30.000Z</EPOCH>
                        <X units="km">-4292.2993743761099</X>
                        <Y units="km">-4898.4173251081002</Y>
                        <Z units="km">-1952.4618713407399</Z>
                        <X_DOT units="km/s">4.8264963204280003</X_DOT>
                        <Y_DOT units="km/s">-2.0069365779321999</Y_DOT>
                        <Z_DOT units="km/s">-5.5977229642573798</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-303T05:09:30.000Z</EPOCH>
                        <X units="km">-752.34835910899199</X>
                        <Y units="km">4402.2884913426296</Y>
                        <Z units="km">5116.2331049013301</Z>
                        <X_DOT units="km/s">-6.7943092611033196</X_DOT>
                        <Y_DOT units="km/s">-3.12016239550334</Y_DOT>
                        <Z_DOT units="km/s">1.67818619827209</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-303T06:09:30.000Z</EPOCH>
                        <X units="km">5244.70778857195</X>
                        <Y units="km">-509.53985903784098</Y>
                        <Z units="km">-4305.3604058201099</Z>
                        <X_DOT units="km/s">3.4799281066763101</X_DOT>
                        <Y_DOT units="km/s">5.8126561177988103</Y_DOT>
                        <Z_DOT units="km/s">3.5518481768900698</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-303T07:11:42.000Z</EPOCH>
                        <X units="km">-5250.9858040978297</X>
                        <Y units="km">-4261.40867035678</Y>
                        <Z units="km">-688.94757288345295</Z>
                        <X_DOT units="km/s">3.47195924344238</X_DOT>
                        <Y_DOT units="km/s">-3.3256626660362101</Y_DOT>
                        <Z_DOT units="km/s">-5.9651598296494397</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-303T08:11:42.000Z</EPOCH>
                        <X units="km">789.13556516384301</X>
                        <Y units="km">4934.4040733887296</Y>
                        <Z units="km">4601.1812708300304</Z>
                        <X_DOT units="km/s">-6.8168109241582497</X_DOT>
                        <Y_DOT units="km/s">-1.74704869627582</Y_DOT>
                        <Z_DOT units="km/s">3.0305971725902201</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-303T09:11:42.000Z</EPOCH>
                        <X units="km">4319.9920738552501</X>
                        <Y units="km">-1793.91033075891</Y>
                        <Z units="km">-4941.8517222051296</Z>
                        <X_DOT units="km/s">4.8633774217339196</X_DOT>
                        <Y_DOT units="km/s">5.4475643740945499</Y_DOT>
                        <Z_DOT units="km/s">2.2722503209283098</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-303T10:11:42.000Z</EPOCH>
                        <X units="km">-6061.4287983689101</X>
                        <Y units="km">-2735.1339648713601</Y>
                        <Z units="km">1394.98684687542</Z>
                        <X_DOT units="km/s">0.87770660001197998</X_DOT>
                        <Y_DOT units="km/s">-4.9257478690562202</Y_DOT>
                        <Z_DOT units="km/s">-5.8060520695224298</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-303T11:11:42.000Z</EPOCH>
                        <X units="km">3106.40614517514</X>
                        <Y units="km">5117.5041745491999</Y>
                        <Z units="km">3216.81635342562</Z>
                        <X_DOT units="km/s">-5.9481463726360904</X_DOT>
                        <Y_DOT units="km/s">0.58498913818423004</Y_DOT>
                        <Z_DOT units="km/s">4.7922443255923204</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-303T12:11:42.000Z</EPOCH>
                        <X units="km">2296.6472125091</X>
                        <Y units="km">-3537.7921835951202</Y>
                        <Z units="km">-5338.58255551001</Z>
                        <X_DOT units="km/s">6.39652652108634</X_DOT>
                        <Y_DOT units="km/s">4.1922259215711399</Y_DOT>
                        <Z_DOT units="km/s">-0.029781863012420001</Z_DOT>
                    </stateVector>
                </data>
            </segment>
        </body>
    </oem>
</ndm>
