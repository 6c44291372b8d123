<?xml version="1.0" encoding="UTF-8" standalone="yes"?>
<ndm>
    <oem id="CCSDS_OEM_VERS" version="2.0">
        <header>
            <CREATION_DATE>2021-351T18:28:50.585Z</CREATION_DATE>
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
                    <START_TIME>2021-351T12:00:00.000Z</START_TIME>
                    <STOP_TIME>2022-001T12:00:00.000Z</STOP_TIME>
                </metadata>
                <data>
                    <COMMENT>Units are in kg and m^2</COMMENT>
                    <COMMENT>MASS=454862.00</COMMENT>
                    <COMMENT>DRAG_AREA=1439.70</COMMENT>
                    <COMMENT>DRAG_COEFF=1.30</COMMENT>
                    <COMMENT>SOLAR_RAD_AREA=0.00</COMMENT>
                    <COMMENT>SOLAR_RAD_COEFF=0.00</COMMENT>
                    <COMMENT>Orbits start at the ascending node epoch </COMMENT>
                    <COMMENT>ISS first asc. node: EPOCH = 2021-12-17T12:43:00.355 $ ORBIT = 3700 $ LAN(DEG) = -120.97174</COMMENT>
                    <COMMENT>ISS last asc. node : EPOCH = 2022-01-01T11:50:49.123 $ ORBIT = 3932 $ LAN(DEG) = 163.26728</COMMENT>
                    <COMMENT>Begin sequence of events</COMMENT>
                    <COMMENT>TRAJECTORY EVENT SUMMARY:</COMMENT>
                    <COMMENT></COMMENT>
                    <COMMENT>|       EVENT        |       TIG        | ORB |   DV    |   HA    |   HP    |</COMMENT>
                    <COMMENT>|                    |       GMT        |     |   M/S   |   KM    |   KM    |</COMMENT>
                    <COMMENT>|                    |                  |     |  (F/S)  |  (NM)   |  (NM)   |</COMMENT>
                    <COMMENT>=============================================================================</COMMENT>
                    <COMMENT> 66S Undock            353:23:50:30.000             0.0     424.7     414.1</COMMENT>
                    <COMMENT>                                                   (0.0)   (229.3)   (223.6)</COMMENT>
                    <COMMENT></COMMENT>
                    <COMMENT> SpX-24 launch         355:10:06:28.000             0.0     424.9     414.0</COMMENT>
                    <COMMENT>                                                   (0.0)   (229.4)   (223.6)</COMMENT>
                    <COMMENT></COMMENT>
                    <COMMENT> SpX-24 Docking        356:09:25:08.000             0.0     425.0     413.7</COMMENT>
                    <COMMENT>                                                   (0.0)   (229.5)   (223.4)</COMMENT>
                    <COMMENT></COMMENT>
                    <COMMENT> 6R-PAO Undock         356:23:03:00.000             0.0     425.2     413.4</COMMENT>
                    <COMMENT>                                                   (0.0)   (229.6)   (223.2)</COMMENT>
                    <COMMENT></COMMENT>
                    <COMMENT> GMT 358 Deboost       358:01:18:00.000             1.1     425.5     413.2</COMMENT>
                    <COMMENT>                                                   (3.6)   (229.8)   (223.1)</COMMENT>
                    <COMMENT></COMMENT>
                    <COMMENT>=============================================================================</COMMENT>
                    <COMMENT>End sequence of events</COMMENT>
                    <stateVector>
                        <EPOCH>2021-357T22:03:00.000Z</EPOCH>
                        <X units="km">-4397.2531315569604</X>
                        <Y units="km">5085.1440727491699</Y>
                        <Z units="km">984.36512614147898</Z>
                        <X_DOT units="km/s">-3.0563889889497902</X_DOT>
                        <Y_DOT units="km/s">-3.7961048958973702</Y_DOT>
                        <Z_DOT units="km/s">5.9156402691250998</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-357T22:07:00.000Z</EPOCH>
                        <X units="km">-4961.6957590731199</X>
                        <Y units="km">3999.9528482324399</Y>
                        <Z units="km">2350.8383718936202</Z>
                        <X_DOT units="km/s">-1.6185564163981301</X_DOT>
                        <Y_DOT units="km/s">-5.1918445908519404</Y_DOT>
                        <Z_DOT units="km/s">5.4018150162528098</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-357T22:11:00.000Z</EPOCH>
                        <X units="km">-5164.7460969478898</X>
                        <Y units="km">2623.4142662332401</Y>
                        <Z units="km">3545.6123116342001</Z>
                        <X_DOT units="km/s">-0.063325977575139997</X_DOT>
                        <Y_DOT units="km/s">-6.20909693407524</Y_DOT>
                        <Z_DOT units="km/s">4.4936746020868599</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-357T22:15:00.000Z</EPOCH>
                        <X units="km">-4991.8143782530597</X>
                        <Y units="km">1055.88173567986</Y>
                        <Z units="km">4481.5499097567699</Z>
                        <X_DOT units="km/s">1.49539671605018</X_DOT>
                        <Y_DOT units="km/s">-6.7738021582021899</Y_DOT>
                        <Z_DOT units="km/s">3.2581985553963202</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-357T22:19:00.000Z</EPOCH>
                        <X units="km">-4455.7777695458099</X>
                        <Y units="km">-588.47873161582095</Y>
                        <Z units="km">5090.5778775032304</Z>
                        <X_DOT units="km/s">2.9441240265389799</X_DOT>
                        <Y_DOT units="km/s">-6.8455562521766202</Y_DOT>
                        <Z_DOT units="km/s">1.7861548318904701</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-357T22:23:00.000Z</EPOCH>
                        <X units="km">-3595.8693212979902</X>
                        <Y units="km">-2190.0896991078798</Y>
                        <Z units="km">5328.5453407468503</Z>
                        <X_DOT units="km/s">4.1779520789355704</X_DOT>
                        <Y_DOT units="km/s">-6.4198229934255702</Y_DOT>
                        <Z_DOT units="km/s">0.18492770218759</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-357T22:27:00.000Z</EPOCH>
                        <X units="km">-2474.7374852388898</X>
                        <Y units="km">-3632.61115214646</Y>
                        <Z units="km">5178.3172741460203</Z>
                        <X_DOT units="km/s">5.1078076427452199</X_DOT>
                        <Y_DOT units="km/s">-5.5279284669006801</Y_DOT>
                        <Z_DOT units="km/s">-1.42910053572769</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-357T22:31:00.000Z</EPOCH>
                        <X units="km">-1173.8764455268399</X>
                        <Y units="km">-4811.3070951925001</Y>
                        <Z units="km">4650.9371724001403</Z>
                        <X_DOT units="km/s">5.6666195497283196</X_DOT>
                        <Y_DOT units="km/s">-4.2346426063777702</Y_DOT>
                        <Z_DOT units="km/s">-2.9388790092571</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-357T22:35:00.000Z</EPOCH>
                        <X units="km">212.23819589009301</X>
                        <Y units="km">-5640.5560252076903</Y>
                        <Z units="km">3784.8032359181502</Z>
                        <X_DOT units="km/s">5.81390761336369</X_DOT>
                        <Y_DOT units="km/s">-2.6335712278469501</Y_DOT>
                        <Z_DOT units="km/s">-4.2348204202369999</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-357T22:39:00.000Z</EPOCH>
                        <X units="km">1582.9267271272599</X>
                        <Y units="km">-6060.0479533208299</Y>
                        <Z units="km">2642.9415754664301</Z>
                        <X_DOT units="km/s">5.5388232745302499</X_DOT>
                        <Y_DOT units="km/s">-0.84081765999138003</Y_DOT>
                        <Z_DOT units="km/s">-5.2225261444775404</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-357T22:43:00.000Z</EPOCH>
                        <X units="km">2838.5973633479498</X>
                        <Y units="km">-6039.2379100431599</Y>
                        <Z units="km">1308.50220516833</Z>
                        <X_DOT units="km/s">4.8612844218137203</X_DOT>
                        <Y_DOT units="km/s">1.0131566268788901</Y_DOT>
                        <Z_DOT units="km/s">-5.8297772035033599</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-357T22:47:00.000Z</EPOCH>
                        <X units="km">3888.0380348475201</X>
                        <Y units="km">-5579.6714964083103</Y>
                        <Z units="km">-121.282012815043</Z>
                        <X_DOT units="km/s">3.83080674443638</X_DOT>
                        <Y_DOT units="km/s">2.7930798705829001</Y_DOT>
                        <Z_DOT units="km/s">-6.0122158891591102</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-357T22:51:00.000Z</EPOCH>
                        <X units="km">4655.1379681803101</X>
                        <Y units="km">-4714.9120700339699</Y>
                        <Z units="km">-1542.2504023231299</Z>
                        <X_DOT units="km/s">2.5229257169769501</X_DOT>
                        <Y_DOT units="km/s">4.3691153046648399</Y_DOT>
                        <Z_DOT units="km/s">-5.7568580101295499</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-357T22:55:00.000Z</EPOCH>
                        <X units="km">5084.47446595167</X>
                        <Y units="km">-3508.03133791347</Y>
                        <Z units="km">-2851.0169386397201</Z>
                        <X_DOT units="km/s">1.03337694319212</X_DOT>
                        <Y_DOT units="km/s">5.6267627275537002</Y_DOT>
                        <Z_DOT units="km/s">-5.0830684449080703</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-357T22:59:00.000Z</EPOCH>
                        <X units="km">5145.2959177497096</X>
                        <Y units="km">-2046.87006607747</Y>
                        <Z units="km">-3952.5739101721701</Z>
                        <X_DOT units="km/s">-0.52930964722996998</X_DOT>
                        <Y_DOT units="km/s">6.4753772566144097</Y_DOT>
                        <Z_DOT units="km/s">-4.0407980095484604</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-357T23:03:00.000Z</EPOCH>
                        <X units="km">4833.6106080721102</X>
                        <Y units="km">-437.49817090888098</Y>
                        <Z units="km">-4767.1740500544402</Z>
                        <X_DOT units="km/s">-2.0520583627307998</X_DOT>
                        <Y_DOT units="km/s">6.8545344608060104</Y_DOT>
                        <Z_DOT units="km/s">-2.7063880482146301</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-357T23:07:00.000Z</EPOCH>
                        <X units="km">4172.2913703337799</X>
                        <Y units="km">1203.5366042506801</Y>
                        <Z units="km">-5235.9738789182502</Z>
                        <X_DOT units="km/s">-3.4253859594803902</X_DOT>
                        <Y_DOT units="km/s">6.7377480343108704</Y_DOT>
                        <Z_DOT units="km/s">-1.1766032778000901</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-357T23:11:00.000Z</EPOCH>
                        <X units="km">3209.2987565693102</X>
                        <Y units="km">2757.5527387571601</Y>
                        <Z units="km">-5325.1179244887699</Z>
                        <X_DOT units="km/s">-4.5508881196206801</X_DOT>
                        <Y_DOT units="km/s">6.1337646206728804</Y_DOT>
                        <Z_DOT units="km/s">0.43831297742787001</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-357T23:15:00.000Z</EPOCH>
                        <X units="km">2014.2164966509899</X>
                        <Y units="km">4112.1328381800604</Y>
                        <Z units="km">-5028.0614115175704</Z>
                        <X_DOT units="km/s">-5.3477682547706804</X_DOT>
                        <Y_DOT units="km/s">5.0856995179219604</Y_DOT>
                        <Z_DOT units="km/s">2.0223192204585199</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-357T23:19:00.000Z</EPOCH>
                        <X units="km">673.35838777119295</X>
                        <Y units="km">5169.0518559198999</Y>
                        <Z units="km">-4366.0368581771299</Z>
                        <X_DOT units="km/s">-5.7582076194202703</X_DOT>
                        <Y_DOT units="km/s">3.66808308368342</Y_DOT>
                        <Z_DOT units="km/s">3.4612447459706499</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-357T23:23:00.000Z</EPOCH>
                        <X units="km">-716.27849567168403</X>
                        <Y units="km">5851.3006811091</Y>
                        <Z units="km">-3386.6776277169101</Z>
                        <X_DOT units="km/s">-5.7515853378547996</X_DOT>
                        <Y_DOT units="km/s">1.98224079301206</Y_DOT>
                        <Z_DOT units="km/s">4.6505739138847897</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-357T23:27:00.000Z</EPOCH>
                        <X units="km">-2053.8877881619001</X>
                        <Y units="km">6108.7544928261896</Y>
                        <Z units="km">-2160.77977384614</Z>
                        <X_DOT units="km/s">-5.3270580124845601</X_DOT>
                        <Y_DOT units="km/s">0.14964444663186999</Y_DOT>
                        <Z_DOT units="km/s">5.5029751238594704</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-357T23:31:00.000Z</EPOCH>
                        <X units="km">-3242.1356681164398</X>
                        <Y units="km">5922.0522389790103</Y>
                        <Z units="km">-777.35452611723804</Z>
                        <X_DOT units="km/s">-4.5143699047438597</X_DOT>
                        <Y_DOT units="km/s">-1.6963619642396499</Y_DOT>
                        <Z_DOT units="km/s">5.9550498477199403</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-357T23:35:00.000Z</EPOCH>
                        <X units="km">-4194.3588886222697</X>
                        <Y units="km">5304.2695109881297</Y>
                        <Z units="km">662.80218034050301</Z>
                        <X_DOT units="km/s">-3.3721884523888201</X_DOT>
                        <Y_DOT units="km/s">-3.4205406867573598</Y_DOT>
                        <Z_DOT units="km/s">5.9726854197572301</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-357T23:39:00.000Z</EPOCH>
                        <X units="km">-4841.0526902206402</X>
                        <Y units="km">4300.1289040435404</Y>
                        <Z units="km">2054.5424073130498</Z>
                        <X_DOT units="km/s">-1.98396129570317</X_DOT>
                        <Y_DOT units="km/s">-4.8961339561269099</Y_DOT>
                        <Z_DOT units="km/s">5.5540151618599003</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-357T23:43:00.000Z</EPOCH>
                        <X units="km">-5135.1008787547498</X>
                        <Y units="km">2982.7514053689401</Y>
                        <Z units="km">3296.2045851480302</Z>
                        <X_DOT units="km/s">-0.45157704772868001</X_DOT>
                        <Y_DOT units="km/s">-6.0148069369495003</Y_DOT>
                        <Z_DOT units="km/s">4.7297941244293504</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-357T23:47:00.000Z</EPOCH>
                        <X units="km">-5055.2546702300097</X>
                        <Y units="km">1448.18978605349</Y>
                        <Z units="km">4297.1975448032099</Z>
                        <X_DOT units="km/s">1.1126826980808999</X_DOT>
                        <Y_DOT units="km/s">-6.6949835677861298</Y_DOT>
                        <Z_DOT units="km/s">3.56085092169991</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-357T23:51:00.000Z</EPOCH>
                        <X units="km">-4607.6097619523098</X>
                        <Y units="km">-191.74779789460499</Y>
                        <Z units="km">4984.6660951181302</Z>
                        <X_DOT units="km/s">2.59471260770504</X_DOT>
                        <Y_DOT units="km/s">-6.8877099833542497</Y_DOT>
                        <Z_DOT units="km/s">2.1331849836097398</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-357T23:55:00.000Z</EPOCH>
                        <X units="km">-3825.00233513073</X>
                        <Y units="km">-1817.76205556021</Y>
                        <Z units="km">5308.7446306362699</Z>
                        <X_DOT units="km/s">3.8870942574376701</X_DOT>
                        <Y_DOT units="km/s">-6.5797872642749899</Y_DOT>
                        <Z_DOT units="km/s">0.55111146702527003</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-357T23:59:00.000Z</EPOCH>
                        <X units="km">-2764.4953402941501</X>
                        <Y units="km">-3311.7304579137599</Y>
                        <Z units="km">5246.0373956570802</Z>
                        <X_DOT units="km/s">4.8965223606458101</X_DOT>
                        <Y_DOT units="km/s">-5.79407043176192</Y_DOT>
                        <Z_DOT units="km/s">-1.07039688881189</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T00:03:00.000Z</EPOCH>
                        <X units="km">-1503.2044681510099</X>
                        <Y units="km">-4565.1763070543402</Y>
                        <Z units="km">4801.2266648498698</Z>
                        <X_DOT units="km/s">5.5501504664076302</X_DOT>
                        <Y_DOT units="km/s">-4.58762754584966</Y_DOT>
                        <Z_DOT units="km/s">-2.6136884612199198</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T00:07:00.000Z</EPOCH>
                        <X units="km">-132.74670222748799</X>
                        <Y units="km">-5487.0604870776897</Y>
                        <Z units="km">4006.7228876101999</Z>
                        <X_DOT units="km/s">5.80071002687224</X_DOT>
                        <Y_DOT units="km/s">-3.0478537872648599</Y_DOT>
                        <Z_DOT units="km/s">-3.9667383545133501</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T00:11:00.000Z</EPOCH>
                        <X units="km">1247.34660921001</X>
                        <Y units="km">-6010.3609401306503</Y>
                        <Z units="km">2920.3419470275098</Z>
                        <X_DOT units="km/s">5.6299260403165299</X_DOT>
                        <Y_DOT units="km/s">-1.2863239732169101</Y_DOT>
                        <Z_DOT units="km/s">-5.03110940382133</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T00:15:00.000Z</EPOCH>
                        <X units="km">2536.8109354491899</X>
                        <Y units="km">-6096.9800003844502</Y>
                        <Z units="km">1621.1776545538901</Z>
                        <X_DOT units="km/s">5.0500669831935099</X_DOT>
                        <Y_DOT units="km/s">0.56890462577453005</Y_DOT>
                        <Z_DOT units="km/s">-5.7290373661867404</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T00:19:00.000Z</EPOCH>
                        <X units="km">3641.96425656776</X>
                        <Y units="km">-5740.6252624099398</Y>
                        <Z units="km">203.88512863243699</Z>
                        <X_DOT units="km/s">4.1034367005309598</X_DOT>
                        <Y_DOT units="km/s">2.38250323195824</Y_DOT>
                        <Z_DOT units="km/s">-6.00948524272816</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T00:23:00.000Z</EPOCH>
                        <X units="km">4482.6100497630196</X>
                        <Y units="km">-4967.3326740696102</Y>
                        <Z units="km">-1228.2698930300601</Z>
                        <X_DOT units="km/s">2.8594093862813401</X_DOT>
                        <Y_DOT units="km/s">4.0221135264937899</Y_DOT>
                        <Z_DOT units="km/s">-5.8522098000259</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T00:27:00.000Z</EPOCH>
                        <X units="km">4997.9414171055396</X>
                        <Y units="km">-3833.5322840817998</Y>
                        <Z units="km">-2571.0469658244501</Z>
                        <X_DOT units="km/s">1.4091321094488201</X_DOT>
                        <Y_DOT units="km/s">5.3684491885361103</Y_DOT>
                        <Z_DOT units="km/s">-5.2693740935855304</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T00:31:00.000Z</EPOCH>
                        <X units="km">5150.9397539417896</X>
                        <Y units="km">-2421.79395110109</Y>
                        <Z units="km">-3726.9182731280598</Z>
                        <X_DOT units="km/s">-0.14159713764581999</X_DOT>
                        <Y_DOT units="km/s">6.3242978316511502</Y_DOT>
                        <Z_DOT units="km/s">-4.3043226664316299</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T00:35:00.000Z</EPOCH>
                        <X units="km">4930.9346161081503</X>
                        <Y units="km">-834.66118036279397</Y>
                        <Z units="km">-4612.1534470689603</Z>
                        <X_DOT units="km/s">-1.68038477841258</X_DOT>
                        <Y_DOT units="km/s">6.8213716009581997</Y_DOT>
                        <Z_DOT units="km/s">-3.0279021993238402</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T00:39:00.000Z</EPOCH>
                        <X units="km">4354.1985082567498</X>
                        <Y units="km">812.87229733852598</Y>
                        <Z units="km">-5162.7818235110399</Z>
                        <X_DOT units="km/s">-3.0964417310984902</X_DOT>
                        <Y_DOT units="km/s">6.8247271369769704</Y_DOT>
                        <Z_DOT units="km/s">-1.5328684580204699</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T00:43:00.000Z</EPOCH>
                        <X units="km">3462.6240947596002</X>
                        <Y units="km">2401.6379067780299</Y>
                        <Z units="km">-5339.0465088009196</Z>
                        <X_DOT units="km/s">-4.2882681154690596</X_DOT>
                        <Y_DOT units="km/s">6.33462254335815</Y_DOT>
                        <Z_DOT units="km/s">0.072958537576839996</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T00:47:00.000Z</EPOCH>
                        <X units="km">2320.6651815113801</X>
                        <Y units="km">3816.7287288545799</Y>
                        <Z units="km">-5128.1348152795899</Z>
                        <X_DOT units="km/s">-5.1703821037929698</X_DOT>
                        <Y_DOT units="km/s">5.3860826443857102</Y_DOT>
                        <Z_DOT units="km/s">1.67412680154272</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T00:51:00.000Z</EPOCH>
                        <X units="km">1010.78845201362</X>
                        <Y units="km">4955.6066786318097</Y>
                        <Z units="km">-4545.0826662732297</Z>
                        <X_DOT units="km/s">-5.6790267001599801</X_DOT>
                        <Y_DOT units="km/s">4.0465951588379596</Y_DOT>
                        <Z_DOT units="km/s">3.1553494490238401</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T00:55:00.000Z</EPOCH>
                        <X units="km">-372.30431808919798</X>
                        <Y units="km">5735.4025059694404</Y>
                        <Z units="km">-3631.7899859685699</Z>
                        <X_DOT units="km/s">-5.7766125456412798</X_DOT>
                        <Y_DOT units="km/s">2.4117074738509801</Y_DOT>
                        <Z_DOT units="km/s">4.4093006746780299</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T00:59:00.000Z</EPOCH>
                        <X units="km">-1728.35185385405</X>
                        <Y units="km">6098.9643963118797</Y>
                        <Z units="km">-2454.20847698222</Z>
                        <X_DOT units="km/s">-5.4548008264470003</X_DOT>
                        <Y_DOT units="km/s">0.59901431509203995</Y_DOT>
                        <Z_DOT units="km/s">5.3441306632189303</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:03:00.000Z</EPOCH>
                        <X units="km">-2958.7506924548602</X>
                        <Y units="km">6019.2183082697002</Y>
                        <Z units="km">-1097.75813956705</Z>
                        <X_DOT units="km/s">-4.7357587962144398</X_DOT>
                        <Y_DOT units="km/s">-1.25991345482962</Y_DOT>
                        <Z_DOT units="km/s">5.8905242497116896</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:07:00.000Z</EPOCH>
                        <X units="km">-3973.7995095838</X>
                        <Y units="km">5501.4058932197704</Y>
                        <Z units="km">338.79472148923497</Z>
                        <X_DOT units="km/s">-3.6711351997723098</X_DOT>
                        <Y_DOT units="km/s">-3.0290409681267501</Y_DOT>
                        <Z_DOT units="km/s">6.0073872230040797</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:11:00.000Z</EPOCH>
                        <X units="km">-4699.4073782185696</X>
                        <Y units="km">4582.9071392327396</Y>
                        <Z units="km">1750.5973232905201</Z>
                        <X_DOT units="km/s">-2.3385825704208298</X_DOT>
                        <Y_DOT units="km/s">-4.5783570841983003</Y_DOT>
                        <Z_DOT units="km/s">5.6854722284688304</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:15:00.000Z</EPOCH>
                        <X units="km">-5082.6702459155504</X>
                        <Y units="km">3330.5527461520701</Y>
                        <Z units="km">3034.5165081221398</Z>
                        <X_DOT units="km/s">-0.83583983772250003</X_DOT>
                        <Y_DOT units="km/s">-5.7940387271627198</Y_DOT>
                        <Z_DOT units="km/s">4.9482889222496</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:18:00.000Z</EPOCH>
                        <X units="km">-5127.7248237167096</X>
                        <Y units="km">2226.3868452735101</Y>
                        <Z units="km">3856.6011356255899</Z>
                        <X_DOT units="km/s">0.33685053368625001</X_DOT>
                        <Y_DOT units="km/s">-6.4322561491511401</Y_DOT>
                        <Z_DOT units="km/s">4.1545814637675997</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:18:02.000Z</EPOCH>
                        <X units="km">-5127.0380845809104</X>
                        <Y units="km">2213.5166857732402</Y>
                        <Z units="km">3864.9004547377699</Z>
                        <X_DOT units="km/s">0.34988829568940999</X_DOT>
                        <Y_DOT units="km/s">-6.4378978899362904</Y_DOT>
                        <Z_DOT units="km/s">4.1447341321427196</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:18:04.000Z</EPOCH>
                        <X units="km">-5126.3252717818305</X>
                        <Y units="km">2200.63527556798</Y>
                        <Z units="km">3873.1800581059301</Z>
                        <X_DOT units="km/s">0.36292418587577002</X_DOT>
                        <Y_DOT units="km/s">-6.4435068494074397</Y_DOT>
                        <Z_DOT units="km/s">4.13486572817283</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:18:06.000Z</EPOCH>
                        <X units="km">-5125.5863891296603</X>
                        <Y units="km">2187.7426802486798</Y>
                        <Z units="km">3881.43990363591</Z>
                        <X_DOT units="km/s">0.37595813768984998</X_DOT>
                        <Y_DOT units="km/s">-6.4490829992699297</Y_DOT>
                        <Z_DOT units="km/s">4.1249763023898796</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:18:08.000Z</EPOCH>
                        <X units="km">-5124.8214405676899</X>
                        <Y units="km">2174.8389654627299</Y>
                        <Z units="km">3889.6799493347098</Z>
                        <X_DOT units="km/s">0.38899008457884998</X_DOT>
                        <Y_DOT units="km/s">-6.4546263113908902</Y_DOT>
                        <Z_DOT units="km/s">4.1150659054428003</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:18:10.000Z</EPOCH>
                        <X units="km">-5124.0304301723199</X>
                        <Y units="km">2161.9241969136001</Y>
                        <Z units="km">3897.9001533107498</Z>
                        <X_DOT units="km/s">0.40201995999319001</X_DOT>
                        <Y_DOT units="km/s">-6.4601367578001003</Y_DOT>
                        <Z_DOT units="km/s">4.10513458809793</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:18:12.000Z</EPOCH>
                        <X units="km">-5123.2133621530602</X>
                        <Y units="km">2148.9984403605499</Y>
                        <Z units="km">3906.10047377409</Z>
                        <X_DOT units="km/s">0.41504769738698</X_DOT>
                        <Y_DOT units="km/s">-6.4656143106909196</Y_DOT>
                        <Z_DOT units="km/s">4.0951824012395202</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:18:14.000Z</EPOCH>
                        <X units="km">-5122.3702408524796</X>
                        <Y units="km">2136.0617616182799</Y>
                        <Z units="km">3914.2808690367001</Z>
                        <X_DOT units="km/s">0.42807323021864002</X_DOT>
                        <Y_DOT units="km/s">-6.4710589424212399</Y_DOT>
                        <Z_DOT units="km/s">4.0852093958701401</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:18:16.000Z</EPOCH>
                        <X units="km">-5121.5010707462498</X>
                        <Y units="km">2123.11422655662</Y>
                        <Z units="km">3922.4412975126402</Z>
                        <X_DOT units="km/s">0.44109649195152001</X_DOT>
                        <Y_DOT units="km/s">-6.4764706255144304</Y_DOT>
                        <Z_DOT units="km/s">4.0752156231110597</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:18:18.000Z</EPOCH>
                        <X units="km">-5120.6058564430996</X>
                        <Y units="km">2110.15590110019</Y>
                        <Z units="km">3930.5817177183699</Z>
                        <X_DOT units="km/s">0.45411741605460998</X_DOT>
                        <Y_DOT units="km/s">-6.4818493326604001</Y_DOT>
                        <Z_DOT units="km/s">4.0652011342025203</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:18:20.000Z</EPOCH>
                        <X units="km">-5119.6846026847998</X>
                        <Y units="km">2097.1868512280498</Y>
                        <Z units="km">3938.7020882729298</Z>
                        <X_DOT units="km/s">0.46713593600324999</X_DOT>
                        <Y_DOT units="km/s">-6.4871950367165603</Y_DOT>
                        <Z_DOT units="km/s">4.0551659805040297</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:18:22.000Z</EPOCH>
                        <X units="km">-5118.7373143462</X>
                        <Y units="km">2084.2071429733701</Y>
                        <Z units="km">3946.8023678981799</Z>
                        <X_DOT units="km/s">0.48015198527988001</X_DOT>
                        <Y_DOT units="km/s">-6.4925077107089004</Y_DOT>
                        <Z_DOT units="km/s">4.0451102134944996</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:18:24.000Z</EPOCH>
                        <X units="km">-5117.7639964351401</X>
                        <Y units="km">2071.2168424231299</Y>
                        <Z units="km">3954.8825154190899</Z>
                        <X_DOT units="km/s">0.49316549737491999</X_DOT>
                        <Y_DOT units="km/s">-6.4977873278330396</Y_DOT>
                        <Z_DOT units="km/s">4.0350338847724201</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:18:26.000Z</EPOCH>
                        <X units="km">-5116.7646540924898</X>
                        <Y units="km">2058.21601571771</Y>
                        <Z units="km">3962.9424897639401</Z>
                        <X_DOT units="km/s">0.50617640578759004</X_DOT>
                        <Y_DOT units="km/s">-6.5030338614552203</Y_DOT>
                        <Z_DOT units="km/s">4.0249370460559</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:18:28.000Z</EPOCH>
                        <X units="km">-5115.7392925921004</X>
                        <Y units="km">2045.20472905062</Y>
                        <Z units="km">3970.9822499645402</Z>
                        <X_DOT units="km/s">0.51918464402683995</X_DOT>
                        <Y_DOT units="km/s">-6.5082472851134696</Y_DOT>
                        <Z_DOT units="km/s">4.0148197491826698</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:18:30.000Z</EPOCH>
                        <X units="km">-5114.6879173408197</X>
                        <Y units="km">2032.1830486680999</Y>
                        <Z units="km">3979.0017551565302</Z>
                        <X_DOT units="km/s">0.53219014561226996</X_DOT>
                        <Y_DOT units="km/s">-6.5134275725185597</Y_DOT>
                        <Z_DOT units="km/s">4.0046820461099903</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:18:32.000Z</EPOCH>
                        <X units="km">-5113.6105338784</X>
                        <Y units="km">2019.15104086879</Y>
                        <Z units="km">3987.0009645795599</Z>
                        <X_DOT units="km/s">0.54519284407515001</X_DOT>
                        <Y_DOT units="km/s">-6.5185746975551098</Y_DOT>
                        <Z_DOT units="km/s">3.9945239889145401</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:18:34.000Z</EPOCH>
                        <X units="km">-5112.5071478775699</X>
                        <Y units="km">2006.10877200342</Y>
                        <Z units="km">3994.9798375775699</Z>
                        <X_DOT units="km/s">0.55819267295941</X_DOT>
                        <Y_DOT units="km/s">-6.5236886342825997</Y_DOT>
                        <Z_DOT units="km/s">3.98434562979222</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:18:36.000Z</EPOCH>
                        <X units="km">-5111.3777651439104</X>
                        <Y units="km">1993.0563084743801</Y>
                        <Z units="km">4002.9383335989901</Z>
                        <X_DOT units="km/s">0.57118956582267999</X_DOT>
                        <Y_DOT units="km/s">-6.5287693569363903</Y_DOT>
                        <Z_DOT units="km/s">3.97414702105783</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:18:38.000Z</EPOCH>
                        <X units="km">-5110.2223916159101</X>
                        <Y units="km">1979.9937167354501</Y>
                        <Z units="km">4010.8764121970098</Z>
                        <X_DOT units="km/s">0.58418345623738999</X_DOT>
                        <Y_DOT units="km/s">-6.5338168399287397</Y_DOT>
                        <Z_DOT units="km/s">3.9639282151447799</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:18:40.000Z</EPOCH>
                        <X units="km">-5109.0410333648697</X>
                        <Y units="km">1966.9210632913901</Y>
                        <Z units="km">4018.7940330298102</Z>
                        <X_DOT units="km/s">0.59717427779189003</X_DOT>
                        <Y_DOT units="km/s">-6.5388310578497597</Y_DOT>
                        <Z_DOT units="km/s">3.9536892646046402</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:18:42.000Z</EPOCH>
                        <X units="km">-5107.8336965949102</X>
                        <Y units="km">1953.83841469759</Y>
                        <Z units="km">4026.6911558607899</Z>
                        <X_DOT units="km/s">0.61016196409154</X_DOT>
                        <Y_DOT units="km/s">-6.5438119854683796</Y_DOT>
                        <Z_DOT units="km/s">3.9434302221066502</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:18:44.000Z</EPOCH>
                        <X units="km">-5106.6003876429304</X>
                        <Y units="km">1940.74583755975</Y>
                        <Z units="km">4034.5677405587899</Z>
                        <X_DOT units="km/s">0.62314644875988001</X_DOT>
                        <Y_DOT units="km/s">-6.54875959773325</Y_DOT>
                        <Z_DOT units="km/s">3.9331511404372099</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:18:46.000Z</EPOCH>
                        <X units="km">-5105.34111297853</X>
                        <Y units="km">1927.64339853348</Y>
                        <Z units="km">4042.4237470983599</Z>
                        <X_DOT units="km/s">0.63612766543978005</X_DOT>
                        <Y_DOT units="km/s">-6.5536738697735997</Y_DOT>
                        <Z_DOT units="km/s">3.9228520724992602</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:18:48.000Z</EPOCH>
                        <X units="km">-5104.0558792040501</X>
                        <Y units="km">1914.5311643239399</Y>
                        <Z units="km">4050.2591355599502</Z>
                        <X_DOT units="km/s">0.64910554779464003</X_DOT>
                        <Y_DOT units="km/s">-6.5585547769001096</Y_DOT>
                        <Z_DOT units="km/s">3.9125330713115698</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:18:50.000Z</EPOCH>
                        <X units="km">-5102.7446930544502</X>
                        <Y units="km">1901.4092016855</Y>
                        <Z units="km">4058.0738661301898</Z>
                        <X_DOT units="km/s">0.66208002950956002</X_DOT>
                        <Y_DOT units="km/s">-6.56340229460569</Y_DOT>
                        <Z_DOT units="km/s">3.9021941900080099</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:18:52.000Z</EPOCH>
                        <X units="km">-5101.4075613973</X>
                        <Y units="km">1888.2775774213501</Y>
                        <Z units="km">4065.8678991020702</Z>
                        <X_DOT units="km/s">0.67505104429254004</X_DOT>
                        <Y_DOT units="km/s">-6.5682163985662001</Y_DOT>
                        <Z_DOT units="km/s">3.8918354818367802</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:18:54.000Z</EPOCH>
                        <X units="km">-5100.0444912327403</X>
                        <Y units="km">1875.1363583831601</Y>
                        <Z units="km">4073.6411948752002</Z>
                        <X_DOT units="km/s">0.68801852587566004</X_DOT>
                        <Y_DOT units="km/s">-6.5729970646411804</Y_DOT>
                        <Z_DOT units="km/s">3.8814570001595201</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:18:56.000Z</EPOCH>
                        <X units="km">-5098.6554896934304</X>
                        <Y units="km">1861.9856114706799</Y>
                        <Z units="km">4081.3937139560198</Z>
                        <X_DOT units="km/s">0.70098240801628997</X_DOT>
                        <Y_DOT units="km/s">-6.5777442688744898</Y_DOT>
                        <Z_DOT units="km/s">3.8710587984504001</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:18:58.000Z</EPOCH>
                        <X units="km">-5097.2405640444504</X>
                        <Y units="km">1848.8254036314099</Y>
                        <Z units="km">4089.1254169580302</Z>
                        <X_DOT units="km/s">0.71394262449829005</X_DOT>
                        <Y_DOT units="km/s">-6.5824579874948403</Y_DOT>
                        <Z_DOT units="km/s">3.8606409302951499</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:19:00.000Z</EPOCH>
                        <X units="km">-5095.7997216833301</X>
                        <Y units="km">1835.65580186017</Y>
                        <Z units="km">4096.8362646020296</Z>
                        <X_DOT units="km/s">0.72689910913313005</X_DOT>
                        <Y_DOT units="km/s">-6.5871381969164</Y_DOT>
                        <Z_DOT units="km/s">3.8502034493900599</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:19:02.000Z</EPOCH>
                        <X units="km">-5094.3329701399198</X>
                        <Y units="km">1822.4768731988099</Y>
                        <Z units="km">4104.5262177162904</Z>
                        <X_DOT units="km/s">0.73985179576115001</X_DOT>
                        <Y_DOT units="km/s">-6.5917848737392104</Y_DOT>
                        <Z_DOT units="km/s">3.8397464095409202</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:19:04.000Z</EPOCH>
                        <X units="km">-5092.8403170763804</X>
                        <Y units="km">1809.2886847357599</Y>
                        <Z units="km">4112.1952372368396</Z>
                        <X_DOT units="km/s">0.75280061825261002</X_DOT>
                        <Y_DOT units="km/s">-6.5963979947495996</Y_DOT>
                        <Z_DOT units="km/s">3.8292698646618599</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:19:06.000Z</EPOCH>
                        <X units="km">-5091.3217702870697</X>
                        <Y units="km">1796.09130360571</Y>
                        <Z units="km">4119.8432842075999</Z>
                        <X_DOT units="km/s">0.76574551050887996</X_DOT>
                        <Y_DOT units="km/s">-6.6009775369205501</Y_DOT>
                        <Z_DOT units="km/s">3.81877386877429</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:19:08.000Z</EPOCH>
                        <X units="km">-5089.7773376985497</X>
                        <Y units="km">1782.8847969891999</Y>
                        <Z units="km">4127.4703197806803</Z>
                        <X_DOT units="km/s">0.77868640646355003</X_DOT>
                        <Y_DOT units="km/s">-6.60552347741194</Y_DOT>
                        <Z_DOT units="km/s">3.8082584760056499</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:19:10.000Z</EPOCH>
                        <X units="km">-5088.2070273694399</X>
                        <Y units="km">1769.66923211229</Y>
                        <Z units="km">4135.0763052165203</Z>
                        <X_DOT units="km/s">0.79162324008347995</X_DOT>
                        <Y_DOT units="km/s">-6.6100357935708001</Y_DOT>
                        <Z_DOT units="km/s">3.7977237405882498</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:19:12.000Z</EPOCH>
                        <X units="km">-5086.6108474904304</X>
                        <Y units="km">1756.44467624612</Y>
                        <Z units="km">4142.6612018841497</Z>
                        <X_DOT units="km/s">0.80455594536983999</X_DOT>
                        <Y_DOT units="km/s">-6.6145144629314201</Y_DOT>
                        <Z_DOT units="km/s">3.7871697168580001</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:19:14.000Z</EPOCH>
                        <X units="km">-5084.9888063841599</X>
                        <Y units="km">1743.2111967066201</Y>
                        <Z units="km">4150.2249712613702</Z>
                        <X_DOT units="km/s">0.81748445635918998</X_DOT>
                        <Y_DOT units="km/s">-6.6189594632154698</Y_DOT>
                        <Z_DOT units="km/s">3.77659645925314</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:19:16.000Z</EPOCH>
                        <X units="km">-5083.3409125051503</X>
                        <Y units="km">1729.96886085405</Y>
                        <Z units="km">4157.7675749349401</Z>
                        <X_DOT units="km/s">0.83040870712435999</X_DOT>
                        <Y_DOT units="km/s">-6.6233707723319997</Y_DOT>
                        <Z_DOT units="km/s">3.7660040223130098</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:19:18.000Z</EPOCH>
                        <X units="km">-5081.6671744397399</X>
                        <Y units="km">1716.7177360926801</Y>
                        <Z units="km">4165.2889746008204</Z>
                        <X_DOT units="km/s">0.84332863177549</X_DOT>
                        <Y_DOT units="km/s">-6.6277483683774001</Y_DOT>
                        <Z_DOT units="km/s">3.7553924606767199</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:19:20.000Z</EPOCH>
                        <X units="km">-5079.9676009060204</X>
                        <Y units="km">1703.4578898704001</Y>
                        <Z units="km">4172.7891320643403</Z>
                        <X_DOT units="km/s">0.85624416446086005</X_DOT>
                        <Y_DOT units="km/s">-6.63209222963527</Y_DOT>
                        <Z_DOT units="km/s">3.7447618290818498</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:19:22.000Z</EPOCH>
                        <X units="km">-5078.2422007537498</X>
                        <Y units="km">1690.1893896783499</Y>
                        <Z units="km">4180.2680092403998</Z>
                        <X_DOT units="km/s">0.86915523936775996</X_DOT>
                        <Y_DOT units="km/s">-6.6364023345762799</Y_DOT>
                        <Z_DOT units="km/s">3.73411218236315</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:19:24.000Z</EPOCH>
                        <X units="km">-5076.4909829642602</X>
                        <Y units="km">1676.91230305054</Y>
                        <Z units="km">4187.7255681536599</Z>
                        <X_DOT units="km/s">0.88206179072332003</X_DOT>
                        <Y_DOT units="km/s">-6.6406786618579403</Y_DOT>
                        <Z_DOT units="km/s">3.7234435754512401</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:19:26.000Z</EPOCH>
                        <X units="km">-5074.7139566503802</X>
                        <Y units="km">1663.6266975634701</Y>
                        <Z units="km">4195.1617709387501</Z>
                        <X_DOT units="km/s">0.89496375279522999</X_DOT>
                        <Y_DOT units="km/s">-6.6449211903242604</Y_DOT>
                        <Z_DOT units="km/s">3.7127560633712702</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:19:28.000Z</EPOCH>
                        <X units="km">-5072.9111310563903</X>
                        <Y units="km">1650.33264083577</Y>
                        <Z units="km">4202.57657984044</Z>
                        <X_DOT units="km/s">0.90786105989246002</X_DOT>
                        <Y_DOT units="km/s">-6.6491298990054499</Y_DOT>
                        <Z_DOT units="km/s">3.70204970124168</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:19:30.000Z</EPOCH>
                        <X units="km">-5071.0825155578996</X>
                        <Y units="km">1637.0302005278299</Y>
                        <Z units="km">4209.9699572138297</Z>
                        <X_DOT units="km/s">0.92075364636593005</X_DOT>
                        <Y_DOT units="km/s">-6.6533047671174801</Y_DOT>
                        <Z_DOT units="km/s">3.6913245442728599</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:19:32.000Z</EPOCH>
                        <X units="km">-5069.2281196617496</X>
                        <Y units="km">1623.7194443414101</Y>
                        <Z units="km">4217.3418655245096</Z>
                        <X_DOT units="km/s">0.93364144660908999</X_DOT>
                        <Y_DOT units="km/s">-6.6574457740616504</Y_DOT>
                        <Z_DOT units="km/s">3.68058064776592</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:19:34.000Z</EPOCH>
                        <X units="km">-5067.3479530059903</X>
                        <Y units="km">1610.4004400193101</Y>
                        <Z units="km">4224.6922673487898</Z>
                        <X_DOT units="km/s">0.94652439505847996</X_DOT>
                        <Y_DOT units="km/s">-6.6615528994240698</Y_DOT>
                        <Z_DOT units="km/s">3.6698180671114198</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:19:36.000Z</EPOCH>
                        <X units="km">-5065.44202535973</X>
                        <Y units="km">1597.07325534493</Y>
                        <Z units="km">4232.0211253738398</Z>
                        <X_DOT units="km/s">0.95940242619419003</X_DOT>
                        <Y_DOT units="km/s">-6.6656261229750902</Y_DOT>
                        <Z_DOT units="km/s">3.6590368577881698</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:19:38.000Z</EPOCH>
                        <X units="km">-5063.5103466230703</X>
                        <Y units="km">1583.73795814198</Y>
                        <Z units="km">4239.3284023978704</Z>
                        <X_DOT units="km/s">0.97227547454033003</X_DOT>
                        <Y_DOT units="km/s">-6.6696654246687404</Y_DOT>
                        <Z_DOT units="km/s">3.6482370753620001</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:19:40.000Z</EPOCH>
                        <X units="km">-5061.5529268270502</X>
                        <Y units="km">1570.3946162740699</Y>
                        <Z units="km">4246.6140613303196</Z>
                        <X_DOT units="km/s">0.98514347466537</X_DOT>
                        <Y_DOT units="km/s">-6.6736707846420602</Y_DOT>
                        <Z_DOT units="km/s">3.6374187754846301</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:19:42.000Z</EPOCH>
                        <X units="km">-5059.5697761334804</X>
                        <Y units="km">1557.0432976443501</Y>
                        <Z units="km">4253.8780651919997</Z>
                        <X_DOT units="km/s">0.99800636118247998</X_DOT>
                        <Y_DOT units="km/s">-6.6776421832144202</Y_DOT>
                        <Z_DOT units="km/s">3.6265820138925302</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:19:44.000Z</EPOCH>
                        <X units="km">-5057.5609048349497</X>
                        <Y units="km">1543.6840701951501</Y>
                        <Z units="km">4261.1203771152896</Z>
                        <X_DOT units="km/s">1.0108640687497801</X_DOT>
                        <Y_DOT units="km/s">-6.6815796008868498</Y_DOT>
                        <Z_DOT units="km/s">3.6157268464058299</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:19:46.000Z</EPOCH>
                        <X units="km">-5055.5263233546502</X>
                        <Y units="km">1530.3170019076199</Y>
                        <Z units="km">4268.3409603442897</Z>
                        <X_DOT units="km/s">1.0237165320705699</X_DOT>
                        <Y_DOT units="km/s">-6.6854830183412899</Y_DOT>
                        <Z_DOT units="km/s">3.6048533289272799</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:19:48.000Z</EPOCH>
                        <X units="km">-5053.4660422463303</X>
                        <Y units="km">1516.9421608013599</Y>
                        <Z units="km">4275.5397782349901</Z>
                        <X_DOT units="km/s">1.03656368589341</X_DOT>
                        <Y_DOT units="km/s">-6.68935241643978</Y_DOT>
                        <Z_DOT units="km/s">3.5939615174412598</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:19:50.000Z</EPOCH>
                        <X units="km">-5051.3800721942098</X>
                        <Y units="km">1503.5596149340699</Y>
                        <Z units="km">4282.7167942554297</Z>
                        <X_DOT units="km/s">1.0494054650122899</X_DOT>
                        <Y_DOT units="km/s">-6.6931877762237804</Y_DOT>
                        <Z_DOT units="km/s">3.5830514680127701</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:19:52.000Z</EPOCH>
                        <X units="km">-5049.2684240128601</X>
                        <Y units="km">1490.1694324012001</Y>
                        <Z units="km">4289.87197198584</Z>
                        <X_DOT units="km/s">1.0622418042666399</X_DOT>
                        <Y_DOT units="km/s">-6.6969890789132602</Y_DOT>
                        <Z_DOT units="km/s">3.5721232367866098</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:19:54.000Z</EPOCH>
                        <X units="km">-5047.1311086471296</X>
                        <Y units="km">1476.7716813355601</Y>
                        <Z units="km">4297.0052751188596</Z>
                        <X_DOT units="km/s">1.0750726385412701</X_DOT>
                        <Y_DOT units="km/s">-6.7007563059059896</Y_DOT>
                        <Z_DOT units="km/s">3.5611768799864501</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:19:56.000Z</EPOCH>
                        <X units="km">-5044.9681371720599</X>
                        <Y units="km">1463.3664299069901</Y>
                        <Z units="km">4304.1166674596097</Z>
                        <X_DOT units="km/s">1.08789790276639</X_DOT>
                        <Y_DOT units="km/s">-6.7044894387766396</Y_DOT>
                        <Z_DOT units="km/s">3.55021245391409</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:19:58.000Z</EPOCH>
                        <X units="km">-5042.7795207927902</X>
                        <Y units="km">1449.9537463220299</Y>
                        <Z units="km">4311.20611292591</Z>
                        <X_DOT units="km/s">1.10071753191744</X_DOT>
                        <Y_DOT units="km/s">-6.7081884592760304</Y_DOT>
                        <Z_DOT units="km/s">3.5392300149486702</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:20:00.000Z</EPOCH>
                        <X units="km">-5040.5652708444304</X>
                        <Y units="km">1436.5336988235199</Y>
                        <Z units="km">4318.27357554844</Z>
                        <X_DOT units="km/s">1.1135314610149301</X_DOT>
                        <Y_DOT units="km/s">-6.7118533493302399</Y_DOT>
                        <Z_DOT units="km/s">3.5282296195460101</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:20:02.000Z</EPOCH>
                        <X units="km">-5038.3253987920498</X>
                        <Y units="km">1423.10635569028</Y>
                        <Z units="km">4325.3190194708304</Z>
                        <X_DOT units="km/s">1.1263396251242499</X_DOT>
                        <Y_DOT units="km/s">-6.7154840910398601</Y_DOT>
                        <Z_DOT units="km/s">3.5172113242379699</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:20:04.000Z</EPOCH>
                        <X units="km">-5036.0599162305198</X>
                        <Y units="km">1409.6717852367501</Y>
                        <Z units="km">4332.3424089498603</Z>
                        <X_DOT units="km/s">1.13914195935542</X_DOT>
                        <Y_DOT units="km/s">-6.71908066667915</Y_DOT>
                        <Z_DOT units="km/s">3.5061751856318701</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:20:06.000Z</EPOCH>
                        <X units="km">-5033.7688348844504</X>
                        <Y units="km">1396.2300558126501</Y>
                        <Z units="km">4339.34370835561</Z>
                        <X_DOT units="km/s">1.15193839886281</X_DOT>
                        <Y_DOT units="km/s">-6.7226430586952501</Y_DOT>
                        <Z_DOT units="km/s">3.4951212604100101</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:20:08.000Z</EPOCH>
                        <X units="km">-5031.45216660809</X>
                        <Y units="km">1382.7812358026399</Y>
                        <Z units="km">4346.3228821715902</Z>
                        <X_DOT units="km/s">1.1647288788447701</X_DOT>
                        <Y_DOT units="km/s">-6.7261712497074004</Y_DOT>
                        <Z_DOT units="km/s">3.4840496053291701</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:20:10.000Z</EPOCH>
                        <X units="km">-5029.1099233852601</X>
                        <Y units="km">1369.32539362597</Y>
                        <Z units="km">4353.2798949949101</Z>
                        <X_DOT units="km/s">1.1775133345433599</X_DOT>
                        <Y_DOT units="km/s">-6.7296652225061999</Y_DOT>
                        <Z_DOT units="km/s">3.4729602772202401</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:20:12.000Z</EPOCH>
                        <X units="km">-5026.7421173292496</X>
                        <Y units="km">1355.8625977361201</Y>
                        <Z units="km">4360.2147115363896</Z>
                        <X_DOT units="km/s">1.1902917012438501</X_DOT>
                        <Y_DOT units="km/s">-6.73312496005288</Y_DOT>
                        <Z_DOT units="km/s">3.46185333298788</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:20:14.000Z</EPOCH>
                        <X units="km">-5024.3487606827302</X>
                        <Y units="km">1342.3929166205101</Y>
                        <Z units="km">4367.1272966207598</Z>
                        <X_DOT units="km/s">1.2030639142744199</X_DOT>
                        <Y_DOT units="km/s">-6.7365504454785698</Y_DOT>
                        <Z_DOT units="km/s">3.4507288296102101</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:20:16.000Z</EPOCH>
                        <X units="km">-5021.9298658176804</X>
                        <Y units="km">1328.91641880009</Y>
                        <Z units="km">4374.0176151867699</Z>
                        <X_DOT units="km/s">1.2158299090056299</X_DOT>
                        <Y_DOT units="km/s">-6.7399416620836803</Y_DOT>
                        <Z_DOT units="km/s">3.4395868241386598</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:20:18.000Z</EPOCH>
                        <X units="km">-5019.4854452353002</X>
                        <Y units="km">1315.4331728290799</Y>
                        <Z units="km">4380.8856322873298</Z>
                        <X_DOT units="km/s">1.22858962085</X_DOT>
                        <Y_DOT units="km/s">-6.7432985933372303</Y_DOT>
                        <Z_DOT units="km/s">3.4284273736977</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:20:20.000Z</EPOCH>
                        <X units="km">-5017.0155115659099</X>
                        <Y units="km">1301.94324729455</Y>
                        <Z units="km">4387.7313130897101</Z>
                        <X_DOT units="km/s">1.2413429852615201</X_DOT>
                        <Y_DOT units="km/s">-6.7466212228762501</Y_DOT>
                        <Z_DOT units="km/s">3.4172505354848002</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:20:22.000Z</EPOCH>
                        <X units="km">-5014.52007756888</X>
                        <Y units="km">1288.44671081618</Y>
                        <Z units="km">4394.5546228756002</Z>
                        <X_DOT units="km/s">1.25408993773519</X_DOT>
                        <Y_DOT units="km/s">-6.7499095345052602</Y_DOT>
                        <Z_DOT units="km/s">3.4060563667703398</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:20:24.000Z</EPOCH>
                        <X units="km">-5011.9991561325696</X>
                        <Y units="km">1274.9436320458301</Y>
                        <Z units="km">4401.3555270413499</Z>
                        <X_DOT units="km/s">1.2668304138064701</X_DOT>
                        <Y_DOT units="km/s">-6.7531635121957203</Y_DOT>
                        <Z_DOT units="km/s">3.3948449248975701</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:20:26.000Z</EPOCH>
                        <X units="km">-5009.45276027421</X>
                        <Y units="km">1261.43407966727</Y>
                        <Z units="km">4408.1339910980296</Z>
                        <X_DOT units="km/s">1.2795643490508299</X_DOT>
                        <Y_DOT units="km/s">-6.7563831400855996</Y_DOT>
                        <Z_DOT units="km/s">3.3836162672827101</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:20:28.000Z</EPOCH>
                        <X units="km">-5006.8809031398396</X>
                        <Y units="km">1247.9181223958201</Y>
                        <Z units="km">4414.8899806716399</Z>
                        <X_DOT units="km/s">1.29229167908317</X_DOT>
                        <Y_DOT units="km/s">-6.75956840247893</Y_DOT>
                        <Z_DOT units="km/s">3.3723704514149602</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:20:30.000Z</EPOCH>
                        <X units="km">-5004.2835980042501</X>
                        <Y units="km">1234.3958289780401</Y>
                        <Z units="km">4421.6234615032299</Z>
                        <X_DOT units="km/s">1.3050123395574</X_DOT>
                        <Y_DOT units="km/s">-6.7627192838454597</Y_DOT>
                        <Z_DOT units="km/s">3.3611075348566302</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:20:32.000Z</EPOCH>
                        <X units="km">-5001.6608582708504</X>
                        <Y units="km">1220.8672681913699</Y>
                        <Z units="km">4428.3343994490297</Z>
                        <X_DOT units="km/s">1.31772626616586</X_DOT>
                        <Y_DOT units="km/s">-6.7658357688202999</Y_DOT>
                        <Z_DOT units="km/s">3.34982757524334</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:20:34.000Z</EPOCH>
                        <X units="km">-4999.0126974716704</X>
                        <Y units="km">1207.3325088438201</Y>
                        <Z units="km">4435.0227604806396</Z>
                        <X_DOT units="km/s">1.33043339463887</X_DOT>
                        <Y_DOT units="km/s">-6.7689178422037299</Y_DOT>
                        <Z_DOT units="km/s">3.3385306302841999</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:20:36.000Z</EPOCH>
                        <X units="km">-4996.3391292672104</X>
                        <Y units="km">1193.7916197736399</Y>
                        <Z units="km">4441.6885106851196</Z>
                        <X_DOT units="km/s">1.3431336607442601</X_DOT>
                        <Y_DOT units="km/s">-6.7719654889609</Y_DOT>
                        <Z_DOT units="km/s">3.3272167577620002</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:20:38.000Z</EPOCH>
                        <X units="km">-4993.6401674464096</X>
                        <Y units="km">1180.24466984898</Y>
                        <Z units="km">4448.33161626521</Z>
                        <X_DOT units="km/s">1.35582700028683</X_DOT>
                        <Y_DOT units="km/s">-6.7749786942217396</Y_DOT>
                        <Z_DOT units="km/s">3.3158860155335201</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:20:40.000Z</EPOCH>
                        <X units="km">-4990.9158259265496</X>
                        <Y units="km">1166.6917279675599</Y>
                        <Z units="km">4454.9520435394097</Z>
                        <X_DOT units="km/s">1.3685133491079999</X_DOT>
                        <Y_DOT units="km/s">-6.7779574432808198</Y_DOT>
                        <Z_DOT units="km/s">3.3045384615298201</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:20:42.000Z</EPOCH>
                        <X units="km">-4988.1661187532</X>
                        <Y units="km">1153.1328630563601</Y>
                        <Z units="km">4461.5497589421502</Z>
                        <X_DOT units="km/s">1.3811926430853001</X_DOT>
                        <Y_DOT units="km/s">-6.7809017215973304</Y_DOT>
                        <Z_DOT units="km/s">3.29317415375648</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:20:44.000Z</EPOCH>
                        <X units="km">-4985.3910601001598</X>
                        <Y units="km">1139.5681440712599</Y>
                        <Z units="km">4468.1247290239698</Z>
                        <X_DOT units="km/s">1.3938648181320299</X_DOT>
                        <Y_DOT units="km/s">-6.7838115147950404</Y_DOT>
                        <Z_DOT units="km/s">3.2817931502940301</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:20:46.000Z</EPOCH>
                        <X units="km">-4982.5906642693299</X>
                        <Y units="km">1125.99763999673</Y>
                        <Z units="km">4474.6769204516304</Z>
                        <X_DOT units="km/s">1.40652981019684</X_DOT>
                        <Y_DOT units="km/s">-6.7866868086623997</Y_DOT>
                        <Z_DOT units="km/s">3.2703955092982202</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:20:48.000Z</EPOCH>
                        <X units="km">-4979.7649456907002</X>
                        <Y units="km">1112.42141984553</Y>
                        <Z units="km">4481.2063000082899</Z>
                        <X_DOT units="km/s">1.4191875552634099</X_DOT>
                        <Y_DOT units="km/s">-6.7895275891526596</Y_DOT>
                        <Z_DOT units="km/s">3.2589812890004102</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:20:50.000Z</EPOCH>
                        <X units="km">-4976.9139189222597</X>
                        <Y units="km">1098.8395526582999</Y>
                        <Z units="km">4487.7128345936399</Z>
                        <X_DOT units="km/s">1.4318379893501401</X_DOT>
                        <Y_DOT units="km/s">-6.7923338423839796</Y_DOT>
                        <Z_DOT units="km/s">3.2475505477079301</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:20:52.000Z</EPOCH>
                        <X units="km">-4974.0375986499203</X>
                        <Y units="km">1085.2521075033101</Y>
                        <Z units="km">4494.1964912240501</Z>
                        <X_DOT units="km/s">1.44448104850986</X_DOT>
                        <Y_DOT units="km/s">-6.7951055546396999</Y_DOT>
                        <Z_DOT units="km/s">3.23610334380446</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:20:54.000Z</EPOCH>
                        <X units="km">-4971.1359996874498</X>
                        <Y units="km">1071.6591534761001</Y>
                        <Z units="km">4500.6572370327503</Z>
                        <X_DOT units="km/s">1.4571166688296</X_DOT>
                        <Y_DOT units="km/s">-6.7978427123685501</Y_DOT>
                        <Z_DOT units="km/s">3.2246397357504102</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:20:56.000Z</EPOCH>
                        <X units="km">-4968.2091369764203</X>
                        <Y units="km">1058.0607596991199</Y>
                        <Z units="km">4507.0950392699697</Z>
                        <X_DOT units="km/s">1.4697447864303901</X_DOT>
                        <Y_DOT units="km/s">-6.80054530218501</Y_DOT>
                        <Z_DOT units="km/s">3.21315978208328</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:20:58.000Z</EPOCH>
                        <X units="km">-4965.2570255861101</X>
                        <Y units="km">1044.45699532145</Y>
                        <Z units="km">4513.50986530308</Z>
                        <X_DOT units="km/s">1.48236533746711</X_DOT>
                        <Y_DOT units="km/s">-6.8032133108696602</Y_DOT>
                        <Z_DOT units="km/s">3.2016635414180299</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:21:00.000Z</EPOCH>
                        <X units="km">-4962.27968071347</X>
                        <Y units="km">1030.84792951843</Y>
                        <Z units="km">4519.9016826167699</Z>
                        <X_DOT units="km/s">1.4949782581283499</X_DOT>
                        <Y_DOT units="km/s">-6.8058467253695198</Y_DOT>
                        <Z_DOT units="km/s">3.1901510724474398</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:21:02.000Z</EPOCH>
                        <X units="km">-4959.2771176830302</X>
                        <Y units="km">1017.23363149135</Y>
                        <Z units="km">4526.2704588131801</Z>
                        <X_DOT units="km/s">1.50758348463637</X_DOT>
                        <Y_DOT units="km/s">-6.8084455327985598</Y_DOT>
                        <Z_DOT units="km/s">3.1786224339424698</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:21:04.000Z</EPOCH>
                        <X units="km">-4956.2493519468499</X>
                        <Y units="km">1003.6141704671001</Y>
                        <Z units="km">4532.6161616120798</Z>
                        <X_DOT units="km/s">1.52018095324706</X_DOT>
                        <Y_DOT units="km/s">-6.8110097204381299</Y_DOT>
                        <Z_DOT units="km/s">3.1670776847525799</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:21:06.000Z</EPOCH>
                        <X units="km">-4953.1963990844497</X>
                        <Y units="km">989.98961569783205</Y>
                        <Z units="km">4538.9387588510199</Z>
                        <X_DOT units="km/s">1.5327706002499499</X_DOT>
                        <Y_DOT units="km/s">-6.8135392757375204</Y_DOT>
                        <Z_DOT units="km/s">3.1555168838060301</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:21:08.000Z</EPOCH>
                        <X units="km">-4950.1182748027104</X>
                        <Y units="km">976.36003646063602</Y>
                        <Z units="km">4545.2382184854696</Z>
                        <X_DOT units="km/s">1.5453523619682901</X_DOT>
                        <Y_DOT units="km/s">-6.8160341863144103</Y_DOT>
                        <Z_DOT units="km/s">3.1439400901102101</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:21:10.000Z</EPOCH>
                        <X units="km">-4947.0149949358602</X>
                        <Y units="km">962.72550205720199</Y>
                        <Z units="km">4551.5145085890199</Z>
                        <X_DOT units="km/s">1.55792617475915</X_DOT>
                        <Y_DOT units="km/s">-6.8184944399555603</Y_DOT>
                        <Z_DOT units="km/s">3.1323473627518501</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:21:12.000Z</EPOCH>
                        <X units="km">-4943.88657544537</X>
                        <Y units="km">949.08608181347097</Y>
                        <Z units="km">4557.7675973534797</Z>
                        <X_DOT units="km/s">1.5704919750135899</X_DOT>
                        <Y_DOT units="km/s">-6.8209200246173198</Y_DOT>
                        <Z_DOT units="km/s">3.1207387608973298</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:21:14.000Z</EPOCH>
                        <X units="km">-4940.7330324198801</X>
                        <Y units="km">935.44184507930504</Y>
                        <Z units="km">4563.9974530891004</Z>
                        <X_DOT units="km/s">1.5830496991568701</X_DOT>
                        <Y_DOT units="km/s">-6.8233109284262801</Y_DOT>
                        <Z_DOT units="km/s">3.1091143437928301</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:21:16.000Z</EPOCH>
                        <X units="km">-4937.55438207517</X>
                        <Y units="km">921.79286122814005</Y>
                        <Z units="km">4570.2040442246998</Z>
                        <X_DOT units="km/s">1.5955992836486901</X_DOT>
                        <Y_DOT units="km/s">-6.8256671396798998</Y_DOT>
                        <Z_DOT units="km/s">3.0974741707645399</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:21:18.000Z</EPOCH>
                        <X units="km">-4934.3506407540599</X>
                        <Y units="km">908.13919965664604</Y>
                        <Z units="km">4576.3873393078202</Z>
                        <X_DOT units="km/s">1.6081406649835099</X_DOT>
                        <Y_DOT units="km/s">-6.8279886468471798</Y_DOT>
                        <Z_DOT units="km/s">3.0858183012188198</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:21:20.000Z</EPOCH>
                        <X units="km">-4931.1218249263202</X>
                        <Y units="km">894.48092978438501</Y>
                        <Z units="km">4582.5473070048902</Z>
                        <X_DOT units="km/s">1.6206737796908699</X_DOT>
                        <Y_DOT units="km/s">-6.8302754385692896</Y_DOT>
                        <Z_DOT units="km/s">3.07414679464225</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:21:22.000Z</EPOCH>
                        <X units="km">-4927.8679511886703</X>
                        <Y units="km">880.81812105346</Y>
                        <Z units="km">4588.6839161014104</Z>
                        <X_DOT units="km/s">1.63319856433577</X_DOT>
                        <Y_DOT units="km/s">-6.8325275036602999</Y_DOT>
                        <Z_DOT units="km/s">3.0624597106017801</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:21:24.000Z</EPOCH>
                        <X units="km">-4924.5890362646196</X>
                        <Y units="km">867.15084292817698</Y>
                        <Z units="km">4594.79713550208</Z>
                        <X_DOT units="km/s">1.6457149555191699</X_DOT>
                        <Y_DOT units="km/s">-6.8347448311078001</Y_DOT>
                        <Z_DOT units="km/s">3.0507571087447198</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:21:26.000Z</EPOCH>
                        <X units="km">-4921.2850970044801</X>
                        <Y units="km">853.47916489468798</Y>
                        <Z units="km">4600.8869342309899</Z>
                        <X_DOT units="km/s">1.65822288987837</X_DOT>
                        <Y_DOT units="km/s">-6.8369274100735797</Y_DOT>
                        <Z_DOT units="km/s">3.0390390487987302</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:21:28.000Z</EPOCH>
                        <X units="km">-4917.9561503852101</X>
                        <Y units="km">839.80315646064901</Y>
                        <Z units="km">4606.9532814317499</Z>
                        <X_DOT units="km/s">1.67072230408758</X_DOT>
                        <Y_DOT units="km/s">-6.8390752298943696</Y_DOT>
                        <Z_DOT units="km/s">3.02730559057182</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:21:30.000Z</EPOCH>
                        <X units="km">-4914.6022135104204</X>
                        <Y units="km">826.12288715486898</Y>
                        <Z units="km">4612.99614636768</Z>
                        <X_DOT units="km/s">1.68321313485847</X_DOT>
                        <Y_DOT units="km/s">-6.84118828008243</Y_DOT>
                        <Z_DOT units="km/s">3.0155567939522099</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:21:32.000Z</EPOCH>
                        <X units="km">-4911.2233036102398</X>
                        <Y units="km">812.43842652695298</Y>
                        <Z units="km">4619.0154984219498</Z>
                        <X_DOT units="km/s">1.69569531894074</X_DOT>
                        <Y_DOT units="km/s">-6.8432665503262502</Y_DOT>
                        <Z_DOT units="km/s">3.0037927189082301</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:21:34.000Z</EPOCH>
                        <X units="km">-4907.8194380412597</X>
                        <Y units="km">798.74984414695405</Y>
                        <Z units="km">4625.0113070977304</Z>
                        <X_DOT units="km/s">1.7081687931227401</X_DOT>
                        <Y_DOT units="km/s">-6.8453100304912002</Y_DOT>
                        <Z_DOT units="km/s">2.9920134254881399</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:21:36.000Z</EPOCH>
                        <X units="km">-4904.3906342864602</X>
                        <Y units="km">785.05720960501606</Y>
                        <Z units="km">4630.9835420183999</Z>
                        <X_DOT units="km/s">1.72063349423214</X_DOT>
                        <Y_DOT units="km/s">-6.8473187106201303</Y_DOT>
                        <Z_DOT units="km/s">2.9802189738199298</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:21:38.000Z</EPOCH>
                        <X units="km">-4900.9369099551304</X>
                        <Y units="km">771.36059251102097</Y>
                        <Z units="km">4636.9321729276498</Z>
                        <X_DOT units="km/s">1.7330893591365999</X_DOT>
                        <Y_DOT units="km/s">-6.8492925809340299</Y_DOT>
                        <Z_DOT units="km/s">2.9684094241110599</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:21:40.000Z</EPOCH>
                        <X units="km">-4897.4582827827799</X>
                        <Y units="km">757.66006249422799</Y>
                        <Z units="km">4642.8571696896697</Z>
                        <X_DOT units="km/s">1.7455363247444899</X_DOT>
                        <Y_DOT units="km/s">-6.8512316318325697</Y_DOT>
                        <Z_DOT units="km/s">2.95658483664816</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:21:42.000Z</EPOCH>
                        <X units="km">-4893.9547706310505</X>
                        <Y units="km">743.95568920291896</Y>
                        <Z units="km">4648.7585022893099</Z>
                        <X_DOT units="km/s">1.7579743280055999</X_DOT>
                        <Y_DOT units="km/s">-6.85313585389469</Y_DOT>
                        <Z_DOT units="km/s">2.9447452717967102</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:21:44.000Z</EPOCH>
                        <X units="km">-4890.4263914876601</X>
                        <Y units="km">730.24754230403801</Y>
                        <Z units="km">4654.63614083223</Z>
                        <X_DOT units="km/s">1.77040330591193</X_DOT>
                        <Y_DOT units="km/s">-6.85500523787913</Y_DOT>
                        <Z_DOT units="km/s">2.93289079000064</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:21:46.000Z</EPOCH>
                        <X units="km">-4886.87316346629</X>
                        <Y units="km">716.53569148283202</Y>
                        <Z units="km">4660.4900555450304</Z>
                        <X_DOT units="km/s">1.7828231954984599</X_DOT>
                        <Y_DOT units="km/s">-6.8568397747249401</Y_DOT>
                        <Z_DOT units="km/s">2.9210214517819599</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:21:48.000Z</EPOCH>
                        <X units="km">-4883.2951048064997</X>
                        <Y units="km">702.82020644248803</Y>
                        <Z units="km">4666.3202167754698</Z>
                        <X_DOT units="km/s">1.7952339338438901</X_DOT>
                        <Y_DOT units="km/s">-6.8586394555519599</Y_DOT>
                        <Z_DOT units="km/s">2.9091373177402402</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:21:50.000Z</EPOCH>
                        <X units="km">-4879.6922338736604</X>
                        <Y units="km">689.10115690377302</Y>
                        <Z units="km">4672.1265949925601</Z>
                        <X_DOT units="km/s">1.8076354580715199</X_DOT>
                        <Y_DOT units="km/s">-6.8604042716612303</Y_DOT>
                        <Z_DOT units="km/s">2.89723844855222</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:21:52.000Z</EPOCH>
                        <X units="km">-4876.0645691588397</X>
                        <Y units="km">675.37861260467105</Y>
                        <Z units="km">4677.9091607867504</Z>
                        <X_DOT units="km/s">1.82002770535001</X_DOT>
                        <Y_DOT units="km/s">-6.8621342145354296</Y_DOT>
                        <Z_DOT units="km/s">2.8853249049712</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:21:54.000Z</EPOCH>
                        <X units="km">-4872.4121292787504</X>
                        <Y units="km">661.65264330001605</Y>
                        <Z units="km">4683.6678848700703</Z>
                        <X_DOT units="km/s">1.8324106128942199</X_DOT>
                        <Y_DOT units="km/s">-6.8638292758392296</Y_DOT>
                        <Z_DOT units="km/s">2.8733967478265501</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:21:56.000Z</EPOCH>
                        <X units="km">-4868.7349329755798</X>
                        <Y units="km">647.92331876113303</Y>
                        <Z units="km">4689.40273807628</Z>
                        <X_DOT units="km/s">1.84478411796604</X_DOT>
                        <Y_DOT units="km/s">-6.86548944741961</Y_DOT>
                        <Z_DOT units="km/s">2.8614540380230999</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:21:58.000Z</EPOCH>
                        <X units="km">-4865.0329991169901</X>
                        <Y units="km">634.19070877547097</Y>
                        <Z units="km">4695.1136913610399</Z>
                        <X_DOT units="km/s">1.8571481578752</X_DOT>
                        <Y_DOT units="km/s">-6.8671147213061596</Y_DOT>
                        <Z_DOT units="km/s">2.84949683654055</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:22:00.000Z</EPOCH>
                        <X units="km">-4861.3063466959502</X>
                        <Y units="km">620.45488314623401</Y>
                        <Z units="km">4700.80071580202</Z>
                        <X_DOT units="km/s">1.8695026699801001</X_DOT>
                        <Y_DOT units="km/s">-6.8687050897113098</Y_DOT>
                        <Z_DOT units="km/s">2.8375252044327999</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:22:02.000Z</EPOCH>
                        <X units="km">-4857.5549948306698</X>
                        <Y units="km">606.71591169201997</Y>
                        <Z units="km">4706.4637825991003</Z>
                        <X_DOT units="km/s">1.8818475916886801</X_DOT>
                        <Y_DOT units="km/s">-6.8702605450305398</Y_DOT>
                        <Z_DOT units="km/s">2.82553920282737</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:22:04.000Z</EPOCH>
                        <X units="km">-4853.7789627644897</X>
                        <Y units="km">592.97386424645401</Y>
                        <Z units="km">4712.1028630744704</Z>
                        <X_DOT units="km/s">1.89418286045915</X_DOT>
                        <Y_DOT units="km/s">-6.8717810798425401</Y_DOT>
                        <Z_DOT units="km/s">2.8135388929246399</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:22:06.000Z</EPOCH>
                        <X units="km">-4849.97826986579</X>
                        <Y units="km">579.22881065781701</Y>
                        <Z units="km">4717.7179286727796</Z>
                        <X_DOT units="km/s">1.9065084138008599</X_DOT>
                        <Y_DOT units="km/s">-6.87326668690931</Y_DOT>
                        <Z_DOT units="km/s">2.8015243359971902</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:22:08.000Z</EPOCH>
                        <X units="km">-4846.1529356278697</X>
                        <Y units="km">565.48082078868697</Y>
                        <Z units="km">4723.3089509613301</Z>
                        <X_DOT units="km/s">1.9188241892750699</X_DOT>
                        <Y_DOT units="km/s">-6.8747173591762696</Y_DOT>
                        <Z_DOT units="km/s">2.7894955933891099</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:22:10.000Z</EPOCH>
                        <X units="km">-4842.3029796688597</X>
                        <Y units="km">551.72996451556401</Y>
                        <Z units="km">4728.8759016301601</Z>
                        <X_DOT units="km/s">1.9311301244957499</X_DOT>
                        <Y_DOT units="km/s">-6.8761330897722601</Y_DOT>
                        <Z_DOT units="km/s">2.77745272651525</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:22:12.000Z</EPOCH>
                        <X units="km">-4838.4284217316099</X>
                        <Y units="km">537.97631172850799</Y>
                        <Z units="km">4734.4187524922099</Z>
                        <X_DOT units="km/s">1.94342615713031</X_DOT>
                        <Y_DOT units="km/s">-6.8775138720095397</Y_DOT>
                        <Z_DOT units="km/s">2.7653957968605098</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:22:14.000Z</EPOCH>
                        <X units="km">-4834.5292816835799</X>
                        <Y units="km">524.21993233077205</Y>
                        <Z units="km">4739.9374754834498</Z>
                        <X_DOT units="km/s">1.95571222490035</X_DOT>
                        <Y_DOT units="km/s">-6.8788596993837299</Y_DOT>
                        <Z_DOT units="km/s">2.7533248659790699</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:22:16.000Z</EPOCH>
                        <X units="km">-4830.6055795167304</X>
                        <Y units="km">510.46089623843301</Y>
                        <Z units="km">4745.4320426630502</Z>
                        <X_DOT units="km/s">1.9679882655824299</X_DOT>
                        <Y_DOT units="km/s">-6.8801705655737404</Y_DOT>
                        <Z_DOT units="km/s">2.7412399954937001</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:22:18.000Z</EPOCH>
                        <X units="km">-4826.6573353474196</X>
                        <Y units="km">496.69927338002901</Y>
                        <Z units="km">4750.9024262134799</Z>
                        <X_DOT units="km/s">1.9802542170087101</X_DOT>
                        <Y_DOT units="km/s">-6.8814464644416002</Y_DOT>
                        <Z_DOT units="km/s">2.7291412470949701</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:22:20.000Z</EPOCH>
                        <X units="km">-4822.6845694162803</X>
                        <Y units="km">482.93513369618898</Y>
                        <Z units="km">4756.3485984406598</Z>
                        <X_DOT units="km/s">1.99251001706764</X_DOT>
                        <Y_DOT units="km/s">-6.8826873900323502</Y_DOT>
                        <Z_DOT units="km/s">2.7170286825405201</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:22:22.000Z</EPOCH>
                        <X units="km">-4818.6873020881003</X>
                        <Y units="km">469.16854713927</Y>
                        <Z units="km">4761.7705317740902</Z>
                        <X_DOT units="km/s">2.0047556037046399</X_DOT>
                        <Y_DOT units="km/s">-6.88389333657378</Y_DOT>
                        <Z_DOT units="km/s">2.7049023636543401</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:22:24.000Z</EPOCH>
                        <X units="km">-4814.6655538517398</X>
                        <Y units="km">455.39958367298999</Y>
                        <Z units="km">4767.1681987669799</Z>
                        <X_DOT units="km/s">2.0169909149226801</X_DOT>
                        <Y_DOT units="km/s">-6.8850642984761903</Y_DOT>
                        <Z_DOT units="km/s">2.6927623523260298</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:22:26.000Z</EPOCH>
                        <X units="km">-4810.6193453199803</X>
                        <Y units="km">441.62831327206698</Y>
                        <Z units="km">4772.5415720964002</Z>
                        <X_DOT units="km/s">2.0292158887829101</X_DOT>
                        <Y_DOT units="km/s">-6.8862002703321803</Y_DOT>
                        <Z_DOT units="km/s">2.6806087105100702</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:22:28.000Z</EPOCH>
                        <X units="km">-4806.5486972294402</X>
                        <Y units="km">427.854805921847</Y>
                        <Z units="km">4777.8906245633698</Z>
                        <X_DOT units="km/s">2.0414304634051801</X_DOT>
                        <Y_DOT units="km/s">-6.8873012469162704</Y_DOT>
                        <Z_DOT units="km/s">2.6684415002251098</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:22:30.000Z</EPOCH>
                        <X units="km">-4802.4536304404</X>
                        <Y units="km">414.07913161794897</Y>
                        <Z units="km">4783.2153290930401</Z>
                        <X_DOT units="km/s">2.0536345769686402</X_DOT>
                        <Y_DOT units="km/s">-6.88836722318461</Y_DOT>
                        <Z_DOT units="km/s">2.6562607835533201</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:22:32.000Z</EPOCH>
                        <X units="km">-4798.3341659367798</X>
                        <Y units="km">400.30136036589801</Y>
                        <Z units="km">4788.5156587347601</Z>
                        <X_DOT units="km/s">2.0658281677121302</X_DOT>
                        <Y_DOT units="km/s">-6.8893981942746301</Y_DOT>
                        <Z_DOT units="km/s">2.6440666226396301</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:22:34.000Z</EPOCH>
                        <X units="km">-4794.1903248258996</X>
                        <Y units="km">386.52156218076198</Y>
                        <Z units="km">4793.7915866622398</Z>
                        <X_DOT units="km/s">2.07801117393478</X_DOT>
                        <Y_DOT units="km/s">-6.8903941555046302</Y_DOT>
                        <Z_DOT units="km/s">2.6318590796911501</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:22:36.000Z</EPOCH>
                        <X units="km">-4790.0221283384799</X>
                        <Y units="km">372.73980708679102</Y>
                        <Z units="km">4799.0430861736804</Z>
                        <X_DOT units="km/s">2.0901835339963299</X_DOT>
                        <Y_DOT units="km/s">-6.8913551023734003</Y_DOT>
                        <Z_DOT units="km/s">2.61963821697648</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:22:38.000Z</EPOCH>
                        <X units="km">-4785.8295978284104</X>
                        <Y units="km">358.95616511705998</Y>
                        <Z units="km">4804.2701306918498</Z>
                        <X_DOT units="km/s">2.1023451863176099</X_DOT>
                        <Y_DOT units="km/s">-6.8922810305597899</Y_DOT>
                        <Z_DOT units="km/s">2.6074040968251202</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:22:40.000Z</EPOCH>
                        <X units="km">-4781.6127547727201</X>
                        <Y units="km">345.17070631310497</Y>
                        <Z units="km">4809.4726937642799</Z>
                        <X_DOT units="km/s">2.1144960693808699</X_DOT>
                        <Y_DOT units="km/s">-6.8931719359222701</Y_DOT>
                        <Z_DOT units="km/s">2.5951567816268599</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:22:42.000Z</EPOCH>
                        <X units="km">-4777.3716207713696</X>
                        <Y units="km">331.38350072456598</Y>
                        <Z units="km">4814.6507490632903</Z>
                        <X_DOT units="km/s">2.1266361217301499</X_DOT>
                        <Y_DOT units="km/s">-6.8940278144985099</Y_DOT>
                        <Z_DOT units="km/s">2.5828963338312598</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:22:44.000Z</EPOCH>
                        <X units="km">-4773.1062175471998</X>
                        <Y units="km">317.59461840882801</Y>
                        <Z units="km">4819.8042703862102</Z>
                        <X_DOT units="km/s">2.1387652819715499</X_DOT>
                        <Y_DOT units="km/s">-6.8948486625048897</Y_DOT>
                        <Z_DOT units="km/s">2.5706228159470101</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:22:46.000Z</EPOCH>
                        <X units="km">-4768.8165669457803</X>
                        <Y units="km">303.80412943066699</Y>
                        <Z units="km">4824.9332316554</Z>
                        <X_DOT units="km/s">2.1508834887735202</X_DOT>
                        <Y_DOT units="km/s">-6.89563447633605</Y_DOT>
                        <Z_DOT units="km/s">2.5583362905415501</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:22:48.000Z</EPOCH>
                        <X units="km">-4764.50269093525</X>
                        <Y units="km">290.01210386189001</Y>
                        <Z units="km">4830.0376069184404</Z>
                        <X_DOT units="km/s">2.16299068086715</X_DOT>
                        <Y_DOT units="km/s">-6.8963852525644</Y_DOT>
                        <Z_DOT units="km/s">2.5460368202404902</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:22:50.000Z</EPOCH>
                        <X units="km">-4760.1646116062502</X>
                        <Y units="km">276.21861178098197</Y>
                        <Z units="km">4835.11737034822</Z>
                        <X_DOT units="km/s">2.1750867970462999</X_DOT>
                        <Y_DOT units="km/s">-6.8971009879397096</Y_DOT>
                        <Z_DOT units="km/s">2.5337244677271902</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:22:52.000Z</EPOCH>
                        <X units="km">-4755.8023511717702</X>
                        <Y units="km">262.42372327275302</Y>
                        <Z units="km">4840.1724962430399</Z>
                        <X_DOT units="km/s">2.18717177616786</X_DOT>
                        <Y_DOT units="km/s">-6.8977816793885403</Y_DOT>
                        <Z_DOT units="km/s">2.5213992957423601</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:22:54.000Z</EPOCH>
                        <X units="km">-4751.4159319670098</X>
                        <Y units="km">248.62750842798101</Y>
                        <Z units="km">4845.2029590267402</Z>
                        <X_DOT units="km/s">2.1992455571518801</X_DOT>
                        <Y_DOT units="km/s">-6.8984273240138902</Y_DOT>
                        <Z_DOT units="km/s">2.5090613670836301</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:22:56.000Z</EPOCH>
                        <X units="km">-4747.0053764492704</X>
                        <Y units="km">234.83003734306399</Y>
                        <Z units="km">4850.20873324882</Z>
                        <X_DOT units="km/s">2.2113080789817099</X_DOT>
                        <Y_DOT units="km/s">-6.89903791909465</Y_DOT>
                        <Z_DOT units="km/s">2.4967107446052399</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:22:58.000Z</EPOCH>
                        <X units="km">-4742.5707071978204</X>
                        <Y units="km">221.03138011966601</Y>
                        <Z units="km">4855.18979358455</Z>
                        <X_DOT units="km/s">2.2233592807041198</X_DOT>
                        <Y_DOT units="km/s">-6.8996134620851803</Y_DOT>
                        <Z_DOT units="km/s">2.4843474912176799</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:23:00.000Z</EPOCH>
                        <X units="km">-4738.1119469137802</X>
                        <Y units="km">207.23160686436799</Y>
                        <Z units="km">4860.14611483506</Z>
                        <X_DOT units="km/s">2.2353991014293699</X_DOT>
                        <Y_DOT units="km/s">-6.9001539506149099</Y_DOT>
                        <Z_DOT units="km/s">2.4719716698873899</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:23:02.000Z</EPOCH>
                        <X units="km">-4733.6291184199899</X>
                        <Y units="km">193.43078768831501</Y>
                        <Z units="km">4865.07767192749</Z>
                        <X_DOT units="km/s">2.2474274803312801</X_DOT>
                        <Y_DOT units="km/s">-6.9006593824878699</Y_DOT>
                        <Z_DOT units="km/s">2.45958334363654</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:23:04.000Z</EPOCH>
                        <X units="km">-4729.1222446608499</X>
                        <Y units="km">179.628992706872</Y>
                        <Z units="km">4869.9844399150497</Z>
                        <X_DOT units="km/s">2.2594443566473199</X_DOT>
                        <Y_DOT units="km/s">-6.9011297556822901</Y_DOT>
                        <Z_DOT units="km/s">2.4471825755427399</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:23:06.000Z</EPOCH>
                        <X units="km">-4724.5913487022599</X>
                        <Y units="km">165.82629203927399</Y>
                        <Z units="km">4874.8663939771805</Z>
                        <X_DOT units="km/s">2.2714496696785602</X_DOT>
                        <Y_DOT units="km/s">-6.9015650683502399</Y_DOT>
                        <Z_DOT units="km/s">2.4347694287388899</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:23:08.000Z</EPOCH>
                        <X units="km">-4720.0364537314199</X>
                        <Y units="km">152.022755808276</Y>
                        <Z units="km">4879.7235094196503</Z>
                        <X_DOT units="km/s">2.2834433587897598</X_DOT>
                        <Y_DOT units="km/s">-6.9019653188172603</Y_DOT>
                        <Z_DOT units="km/s">2.42234396641296</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:23:10.000Z</EPOCH>
                        <X units="km">-4715.4575830567601</X>
                        <Y units="km">138.21845413981001</Y>
                        <Z units="km">4884.5557616746501</Z>
                        <X_DOT units="km/s">2.2954253634093602</X_DOT>
                        <Y_DOT units="km/s">-6.9023305055819701</Y_DOT>
                        <Z_DOT units="km/s">2.40990625180787</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:23:12.000Z</EPOCH>
                        <X units="km">-4710.8547601077798</X>
                        <Y units="km">124.41345716263901</Y>
                        <Z units="km">4889.3631263008901</Z>
                        <X_DOT units="km/s">2.3073956230294299</X_DOT>
                        <Y_DOT units="km/s">-6.9026606273158402</Y_DOT>
                        <Z_DOT units="km/s">2.39745634822137</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:23:14.000Z</EPOCH>
                        <X units="km">-4706.2280084349404</X>
                        <Y units="km">110.607835008009</Y>
                        <Z units="km">4894.1455789837801</Z>
                        <X_DOT units="km/s">2.31935407720569</X_DOT>
                        <Y_DOT units="km/s">-6.9029556828627996</Y_DOT>
                        <Z_DOT units="km/s">2.3849943190059402</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:23:16.000Z</EPOCH>
                        <X units="km">-4701.5773517095104</X>
                        <Y units="km">96.801657809305496</Y>
                        <Z units="km">4898.9030955354401</Z>
                        <X_DOT units="km/s">2.3313006655574799</X_DOT>
                        <Y_DOT units="km/s">-6.9032156712390504</Y_DOT>
                        <Z_DOT units="km/s">2.3725202275687201</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:23:18.000Z</EPOCH>
                        <X units="km">-4696.90281372347</X>
                        <Y units="km">82.994995701711304</Y>
                        <Z units="km">4903.6356518948796</Z>
                        <X_DOT units="km/s">2.3432353277677298</X_DOT>
                        <Y_DOT units="km/s">-6.9034405916328003</Y_DOT>
                        <Z_DOT units="km/s">2.3600341373714602</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:23:20.000Z</EPOCH>
                        <X units="km">-4692.2044183893704</X>
                        <Y units="km">69.187918821859796</Y>
                        <Z units="km">4908.3432241280898</Z>
                        <X_DOT units="km/s">2.3551580035829298</X_DOT>
                        <Y_DOT units="km/s">-6.9036304434040403</Y_DOT>
                        <Z_DOT units="km/s">2.3475361119304998</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:23:22.000Z</EPOCH>
                        <X units="km">-4687.4821897401998</X>
                        <Y units="km">55.380497307492902</Y>
                        <Z units="km">4913.02578842815</Z>
                        <X_DOT units="km/s">2.3670686328130999</X_DOT>
                        <Y_DOT units="km/s">-6.9037852260844197</Y_DOT>
                        <Z_DOT units="km/s">2.33502621481674</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:23:24.000Z</EPOCH>
                        <X units="km">-4682.7361519292599</X>
                        <Y units="km">41.572801297117799</Y>
                        <Z units="km">4917.6833211153298</Z>
                        <X_DOT units="km/s">2.37896715533173</X_DOT>
                        <Y_DOT units="km/s">-6.90390493937704</Y_DOT>
                        <Z_DOT units="km/s">2.32250450965571</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:23:26.000Z</EPOCH>
                        <X units="km">-4677.9663292300502</X>
                        <Y units="km">27.764900929664002</Y>
                        <Z units="km">4922.3157986371898</Z>
                        <X_DOT units="km/s">2.3908535110758198</X_DOT>
                        <Y_DOT units="km/s">-6.9039895831563998</Y_DOT>
                        <Z_DOT units="km/s">2.3099710601274901</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:23:28.000Z</EPOCH>
                        <X units="km">-4673.1727460361399</X>
                        <Y units="km">13.956866344141</Y>
                        <Z units="km">4926.9231975687499</Z>
                        <X_DOT units="km/s">2.4027276400457902</X_DOT>
                        <Y_DOT units="km/s">-6.9040391574682802</Y_DOT>
                        <Z_DOT units="km/s">2.29742592996686</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:23:30.000Z</EPOCH>
                        <X units="km">-4668.3554268610096</X>
                        <Y units="km">0.14876767929501</Y>
                        <Z units="km">4931.5054946125001</Z>
                        <X_DOT units="km/s">2.4145894823054999</X_DOT>
                        <Y_DOT units="km/s">-6.9040536625296998</Y_DOT>
                        <Z_DOT units="km/s">2.2848691829632499</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:23:32.000Z</EPOCH>
                        <X units="km">-4663.5143963379796</X>
                        <Y units="km">-13.6593249267326</Y>
                        <Z units="km">4936.0626665986001</Z>
                        <X_DOT units="km/s">2.4264389779822602</X_DOT>
                        <Y_DOT units="km/s">-6.90403309872893</Y_DOT>
                        <Z_DOT units="km/s">2.2723008829608702</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:23:34.000Z</EPOCH>
                        <X units="km">-4658.6496792200096</X>
                        <Y units="km">-27.467341336748401</Y>
                        <Z units="km">4940.5946904849397</Z>
                        <X_DOT units="km/s">2.43827606726681</X_DOT>
                        <Y_DOT units="km/s">-6.9039774666254603</Y_DOT>
                        <Z_DOT units="km/s">2.2597210938587202</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:23:36.000Z</EPOCH>
                        <X units="km">-4653.7613003796696</X>
                        <Y units="km">-41.275211414849402</Y>
                        <Z units="km">4945.1015433572702</Z>
                        <X_DOT units="km/s">2.4501006904133402</X_DOT>
                        <Y_DOT units="km/s">-6.9038867669500998</Y_DOT>
                        <Z_DOT units="km/s">2.24712987961068</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:23:38.000Z</EPOCH>
                        <X units="km">-4648.8492848089099</X>
                        <Y units="km">-55.082865026765198</Y>
                        <Z units="km">4949.5832024292904</Z>
                        <X_DOT units="km/s">2.4619127877395601</X_DOT>
                        <Y_DOT units="km/s">-6.9037610006049999</Y_DOT>
                        <Z_DOT units="km/s">2.2345273042255598</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:23:40.000Z</EPOCH>
                        <X units="km">-4643.9136576190003</X>
                        <Y units="km">-68.890232040201496</Y>
                        <Z units="km">4954.0396450427897</Z>
                        <X_DOT units="km/s">2.4737122996267198</X_DOT>
                        <Y_DOT units="km/s">-6.9036001686638002</Y_DOT>
                        <Z_DOT units="km/s">2.2219134317672</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:23:42.000Z</EPOCH>
                        <X units="km">-4638.9544440403997</X>
                        <Y units="km">-82.6972423251827</Y>
                        <Z units="km">4958.47084866772</Z>
                        <X_DOT units="km/s">2.48549916651967</X_DOT>
                        <Y_DOT units="km/s">-6.9034042723717501</Y_DOT>
                        <Z_DOT units="km/s">2.20928832635449</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:23:44.000Z</EPOCH>
                        <X units="km">-4633.9716694225799</X>
                        <Y units="km">-96.503825754395393</Y>
                        <Z units="km">4962.87679090235</Z>
                        <X_DOT units="km/s">2.4972733289269802</X_DOT>
                        <Y_DOT units="km/s">-6.9031733131458797</Y_DOT>
                        <Z_DOT units="km/s">2.1966520521614501</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:23:46.000Z</EPOCH>
                        <X units="km">-4628.96535923397</X>
                        <Y units="km">-110.30991220353199</Y>
                        <Z units="km">4967.2574494733299</Z>
                        <X_DOT units="km/s">2.5090347274210099</X_DOT>
                        <Y_DOT units="km/s">-6.9029072925751702</Y_DOT>
                        <Z_DOT units="km/s">2.1840046734172902</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:23:48.000Z</EPOCH>
                        <X units="km">-4623.9355390617502</X>
                        <Y units="km">-124.115431551637</Y>
                        <Z units="km">4971.6128022358398</Z>
                        <X_DOT units="km/s">2.5207833026380801</X_DOT>
                        <Y_DOT units="km/s">-6.9026062124207899</Y_DOT>
                        <Z_DOT units="km/s">2.1713462544064499</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:23:50.000Z</EPOCH>
                        <X units="km">-4618.8822346118004</X>
                        <Y units="km">-137.92031368144501</Y>
                        <Z units="km">4975.9428271736697</Z>
                        <X_DOT units="km/s">2.5325189952785698</X_DOT>
                        <Y_DOT units="km/s">-6.9022700746162897</Y_DOT>
                        <Z_DOT units="km/s">2.1586768594685899</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:23:52.000Z</EPOCH>
                        <X units="km">-4613.8054717085197</X>
                        <Y units="km">-151.72448847973499</Y>
                        <Z units="km">4980.2475023993602</Z>
                        <X_DOT units="km/s">2.5442417461071201</X_DOT>
                        <Y_DOT units="km/s">-6.9018988812679103</Y_DOT>
                        <Z_DOT units="km/s">2.1459965529986702</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:23:54.000Z</EPOCH>
                        <X units="km">-4608.7052762946996</X>
                        <Y units="km">-165.52788583767</Y>
                        <Z units="km">4984.5268061542802</Z>
                        <X_DOT units="km/s">2.5559514959528098</X_DOT>
                        <Y_DOT units="km/s">-6.9014926346548204</Y_DOT>
                        <Z_DOT units="km/s">2.13330539944692</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:23:56.000Z</EPOCH>
                        <X units="km">-4603.5816744314297</X>
                        <Y units="km">-179.33043565114201</Y>
                        <Z units="km">4988.7807168087602</Z>
                        <X_DOT units="km/s">2.5676481857093698</X_DOT>
                        <Y_DOT units="km/s">-6.9010513372294202</Y_DOT>
                        <Z_DOT units="km/s">2.12060346331881</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:23:58.000Z</EPOCH>
                        <X units="km">-4598.4346922979503</X>
                        <Y units="km">-193.13206782112599</Y>
                        <Z units="km">4993.00921286221</Z>
                        <X_DOT units="km/s">2.5793317563354501</X_DOT>
                        <Y_DOT units="km/s">-6.9005749916176597</Y_DOT>
                        <Z_DOT units="km/s">2.1078908091750401</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:24:00.000Z</EPOCH>
                        <X units="km">-4593.2643561914902</X>
                        <Y units="km">-206.93271225401801</Y>
                        <Z units="km">4997.2122729431903</Z>
                        <X_DOT units="km/s">2.59100214885484</X_DOT>
                        <Y_DOT units="km/s">-6.9000636006193403</Y_DOT>
                        <Z_DOT units="km/s">2.0951675016314999</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:24:02.000Z</EPOCH>
                        <X units="km">-4588.0706925272098</X>
                        <Y units="km">-220.73229886199101</Y>
                        <Z units="km">5001.3898758095802</Z>
                        <X_DOT units="km/s">2.6026593043567599</X_DOT>
                        <Y_DOT units="km/s">-6.8995171672084501</Y_DOT>
                        <Z_DOT units="km/s">2.0824336053591601</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:24:04.000Z</EPOCH>
                        <X units="km">-4582.8537278379799</X>
                        <Y units="km">-234.53075756333899</Y>
                        <Z units="km">5005.5420003486297</Z>
                        <X_DOT units="km/s">2.61430316399619</X_DOT>
                        <Y_DOT units="km/s">-6.8989356945334999</Y_DOT>
                        <Z_DOT units="km/s">2.0696891850839898</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:24:06.000Z</EPOCH>
                        <X units="km">-4577.6134887743201</X>
                        <Y units="km">-248.328018282827</Y>
                        <Z units="km">5009.6686255771001</Z>
                        <X_DOT units="km/s">2.6259336689941799</X_DOT>
                        <Y_DOT units="km/s">-6.8983191859178898</Y_DOT>
                        <Z_DOT units="km/s">2.0569343055868301</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:24:08.000Z</EPOCH>
                        <X units="km">-4572.35000210424</X>
                        <Y units="km">-262.12401095204501</Y>
                        <Z units="km">5013.7697306413802</Z>
                        <X_DOT units="km/s">2.63755076063822</X_DOT>
                        <Y_DOT units="km/s">-6.8976676448602401</Y_DOT>
                        <Z_DOT units="km/s">2.0441690317032699</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:24:10.000Z</EPOCH>
                        <X units="km">-4567.0632947130998</X>
                        <Y units="km">-275.91866550975197</Y>
                        <Z units="km">5017.84529481758</Z>
                        <X_DOT units="km/s">2.6491543802825701</X_DOT>
                        <Y_DOT units="km/s">-6.8969810750347396</Y_DOT>
                        <Z_DOT units="km/s">2.0313934283234598</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:24:12.000Z</EPOCH>
                        <X units="km">-4561.7533936034897</X>
                        <Y units="km">-289.71191190223499</Y>
                        <Z units="km">5021.8952975116399</Z>
                        <X_DOT units="km/s">2.6607444693487099</X_DOT>
                        <Y_DOT units="km/s">-6.8962594802914898</Y_DOT>
                        <Z_DOT units="km/s">2.0186075603918998</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:24:14.000Z</EPOCH>
                        <X units="km">-4556.4203258951002</X>
                        <Y units="km">-303.50368008365399</Y>
                        <Z units="km">5025.9197182594498</Z>
                        <X_DOT units="km/s">2.6723209693257002</X_DOT>
                        <Y_DOT units="km/s">-6.8955028646568897</Y_DOT>
                        <Z_DOT units="km/s">2.0058114929072199</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:24:16.000Z</EPOCH>
                        <X units="km">-4551.06411882455</X>
                        <Y units="km">-317.29390001640002</Y>
                        <Z units="km">5029.9185367269301</Z>
                        <X_DOT units="km/s">2.68388382177063</X_DOT>
                        <Y_DOT units="km/s">-6.8947112323339201</Y_DOT>
                        <Z_DOT units="km/s">1.99300529092195</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:24:18.000Z</EPOCH>
                        <X units="km">-4545.6847997452896</X>
                        <Y units="km">-331.08250167144598</Y>
                        <Z units="km">5033.8917327101999</Z>
                        <X_DOT units="km/s">2.6954329683090901</X_DOT>
                        <Y_DOT units="km/s">-6.8938845877025203</Y_DOT>
                        <Z_DOT units="km/s">1.98018901954223</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:24:20.000Z</EPOCH>
                        <X units="km">-4540.2823961274498</X>
                        <Y units="km">-344.86941502870502</Y>
                        <Z units="km">5037.8392861356097</Z>
                        <X_DOT units="km/s">2.7069683506356101</X_DOT>
                        <Y_DOT units="km/s">-6.8930229353199097</Y_DOT>
                        <Z_DOT units="km/s">1.9673627439274799</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:24:22.000Z</EPOCH>
                        <X units="km">-4534.8569355577101</X>
                        <Y units="km">-358.65457007737803</Y>
                        <Z units="km">5041.7611770598996</Z>
                        <X_DOT units="km/s">2.7184899105141298</X_DOT>
                        <Y_DOT units="km/s">-6.8921262799208796</Y_DOT>
                        <Z_DOT units="km/s">1.95452652929008</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:24:24.000Z</EPOCH>
                        <X units="km">-4529.40844573914</X>
                        <Y units="km">-372.437896816315</Y>
                        <Z units="km">5045.6573856702698</Z>
                        <X_DOT units="km/s">2.7299975897785198</X_DOT>
                        <Y_DOT units="km/s">-6.8911946264181099</Y_DOT>
                        <Z_DOT units="km/s">1.9416804408950401</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:24:26.000Z</EPOCH>
                        <X units="km">-4523.9369544910696</X>
                        <Y units="km">-386.21932525437097</Y>
                        <Z units="km">5049.52789228452</Z>
                        <X_DOT units="km/s">2.7414913303330799</X_DOT>
                        <Y_DOT units="km/s">-6.8902279799024502</Y_DOT>
                        <Z_DOT units="km/s">1.9288245440595599</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:24:28.000Z</EPOCH>
                        <X units="km">-4518.4424897489698</X>
                        <Y units="km">-399.99878541075901</Y>
                        <Z units="km">5053.3726773511198</Z>
                        <X_DOT units="km/s">2.75297107415303</X_DOT>
                        <Y_DOT units="km/s">-6.8892263456431602</Y_DOT>
                        <Z_DOT units="km/s">1.9159589041526299</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:24:30.000Z</EPOCH>
                        <X units="km">-4512.9250795642502</X>
                        <Y units="km">-413.77620731540901</Y>
                        <Z units="km">5057.1917214493596</Z>
                        <X_DOT units="km/s">2.7644367632850599</X_DOT>
                        <Y_DOT units="km/s">-6.8881897290882304</Y_DOT>
                        <Z_DOT units="km/s">1.9030835865946001</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:24:32.000Z</EPOCH>
                        <X units="km">-4507.3847521042098</X>
                        <Y units="km">-427.55152100932798</Y>
                        <Z units="km">5060.9850052893798</Z>
                        <X_DOT units="km/s">2.77588833984787</X_DOT>
                        <Y_DOT units="km/s">-6.8871181358645002</Y_DOT>
                        <Z_DOT units="km/s">1.8901986568567299</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:24:34.000Z</EPOCH>
                        <X units="km">-4501.8215356517803</X>
                        <Y units="km">-441.32465654495502</Y>
                        <Z units="km">5064.7525097123398</Z>
                        <X_DOT units="km/s">2.7873257460326899</X_DOT>
                        <Y_DOT units="km/s">-6.8860115717779697</Y_DOT>
                        <Z_DOT units="km/s">1.8773041804606601</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:24:36.000Z</EPOCH>
                        <X units="km">-4496.2354586054898</X>
                        <Y units="km">-455.09554398651801</Y>
                        <Z units="km">5068.4942156904999</Z>
                        <X_DOT units="km/s">2.7987489241037999</X_DOT>
                        <Y_DOT units="km/s">-6.8848700428139198</Y_DOT>
                        <Z_DOT units="km/s">1.86440022297793</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:24:38.000Z</EPOCH>
                        <X units="km">-4490.6265494792196</X>
                        <Y units="km">-468.86411341039798</Y>
                        <Z units="km">5072.2101043272796</Z>
                        <X_DOT units="km/s">2.8101578163991499</X_DOT>
                        <Y_DOT units="km/s">-6.8836935551370901</Y_DOT>
                        <Z_DOT units="km/s">1.8514868500294299</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:24:40.000Z</EPOCH>
                        <X units="km">-4484.9948369021304</X>
                        <Y units="km">-482.63029490548303</Y>
                        <Z units="km">5075.9001568574204</Z>
                        <X_DOT units="km/s">2.8215523653308101</X_DOT>
                        <Y_DOT units="km/s">-6.8824821150917801</Y_DOT>
                        <Z_DOT units="km/s">1.8385641272848501</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:24:42.000Z</EPOCH>
                        <X units="km">-4479.3403496184801</X>
                        <Y units="km">-496.39401857353101</Y>
                        <Z units="km">5079.5643546470301</Z>
                        <X_DOT units="km/s">2.8329325133855998</X_DOT>
                        <Y_DOT units="km/s">-6.8812357292020296</Y_DOT>
                        <Z_DOT units="km/s">1.82563212046213</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:24:44.000Z</EPOCH>
                        <X units="km">-4473.6631164874698</X>
                        <Y units="km">-510.15521452952697</Y>
                        <Z units="km">5083.2026791937196</Z>
                        <X_DOT units="km/s">2.8442982031255699</X_DOT>
                        <Y_DOT units="km/s">-6.8799544041716096</Y_DOT>
                        <Z_DOT units="km/s">1.8126908953268199</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:24:46.000Z</EPOCH>
                        <X units="km">-4467.9631664831004</X>
                        <Y units="km">-523.91381290204299</Y>
                        <Z units="km">5086.8151121266701</Z>
                        <X_DOT units="km/s">2.8556493771885698</X_DOT>
                        <Y_DOT units="km/s">-6.8786381468841498</Y_DOT>
                        <Z_DOT units="km/s">1.79974051769153</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:24:48.000Z</EPOCH>
                        <X units="km">-4462.2405286940302</X>
                        <Y units="km">-537.66974383359695</Y>
                        <Z units="km">5090.4016352067301</Z>
                        <X_DOT units="km/s">2.8669859782887901</X_DOT>
                        <Y_DOT units="km/s">-6.87728696440311</Y_DOT>
                        <Z_DOT units="km/s">1.7867810534152699</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:24:50.000Z</EPOCH>
                        <X units="km">-4456.4952323234002</X>
                        <Y units="km">-551.42293748101702</Y>
                        <Z units="km">5093.9622303265096</Z>
                        <X_DOT units="km/s">2.8783079492172399</X_DOT>
                        <Y_DOT units="km/s">-6.8759008639717898</Y_DOT>
                        <Z_DOT units="km/s">1.7738125684028601</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:24:52.000Z</EPOCH>
                        <X units="km">-4450.7273066887001</X>
                        <Y units="km">-565.17332401579597</Y>
                        <Z units="km">5097.4968795104796</Z>
                        <X_DOT units="km/s">2.8896152328423099</X_DOT>
                        <Y_DOT units="km/s">-6.87447985301334</Y_DOT>
                        <Z_DOT units="km/s">1.7608351286042201</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:24:54.000Z</EPOCH>
                        <X units="km">-4444.9367812215996</X>
                        <Y units="km">-578.92083362445101</Y>
                        <Z units="km">5101.0055649150599</Z>
                        <X_DOT units="km/s">2.9009077721102701</X_DOT>
                        <Y_DOT units="km/s">-6.8730239391306203</Y_DOT>
                        <Z_DOT units="km/s">1.7478488000137999</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:24:56.000Z</EPOCH>
                        <X units="km">-4439.12368546781</X>
                        <Y units="km">-592.66539650888603</Y>
                        <Z units="km">5104.4882688286998</Z>
                        <X_DOT units="km/s">2.9121855100457399</X_DOT>
                        <Y_DOT units="km/s">-6.8715331301061999</Y_DOT>
                        <Z_DOT units="km/s">1.73485364866986</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:24:58.000Z</EPOCH>
                        <X units="km">-4433.2880490869102</X>
                        <Y units="km">-606.40694288675195</Y>
                        <Z units="km">5107.9449736719598</Z>
                        <X_DOT units="km/s">2.9234483897521901</X_DOT>
                        <Y_DOT units="km/s">-6.8700074339021802</Y_DOT>
                        <Z_DOT units="km/s">1.72184974065385</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:25:00.000Z</EPOCH>
                        <X units="km">-4427.4299018521697</X>
                        <Y units="km">-620.14540299179896</Y>
                        <Z units="km">5111.3756619976102</Z>
                        <X_DOT units="km/s">2.9346963544123801</X_DOT>
                        <Y_DOT units="km/s">-6.8684468586601</Y_DOT>
                        <Z_DOT units="km/s">1.70883714208969</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:25:02.000Z</EPOCH>
                        <X units="km">-4421.5492736504502</X>
                        <Y units="km">-633.88070707424299</Y>
                        <Z units="km">5114.78031649073</Z>
                        <X_DOT units="km/s">2.9459293472888701</X_DOT>
                        <Y_DOT units="km/s">-6.8668514127007096</Y_DOT>
                        <Z_DOT units="km/s">1.6958159191431801</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:25:04.000Z</EPOCH>
                        <X units="km">-4415.6461944819803</X>
                        <Y units="km">-647.61278540112005</Y>
                        <Z units="km">5118.1589199687396</Z>
                        <X_DOT units="km/s">2.9571473117243801</X_DOT>
                        <Y_DOT units="km/s">-6.8652211045238696</Y_DOT>
                        <Z_DOT units="km/s">1.6827861380212601</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:25:06.000Z</EPOCH>
                        <X units="km">-4409.7206944602303</X>
                        <Y units="km">-661.34156825664195</Y>
                        <Z units="km">5121.5114553815301</Z>
                        <X_DOT units="km/s">2.9683501911422598</X_DOT>
                        <Y_DOT units="km/s">-6.8635559428082296</Y_DOT>
                        <Z_DOT units="km/s">1.6697478649713799</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:25:08.000Z</EPOCH>
                        <X units="km">-4403.7728038117502</X>
                        <Y units="km">-675.06698594256102</Y>
                        <Z units="km">5124.8379058115297</Z>
                        <X_DOT units="km/s">2.97953792904686</X_DOT>
                        <Y_DOT units="km/s">-6.8618559364110796</Y_DOT>
                        <Z_DOT units="km/s">1.65670116628084</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:25:10.000Z</EPOCH>
                        <X units="km">-4397.8025528759999</X>
                        <Y units="km">-688.78896877851901</Y>
                        <Z units="km">5128.1382544737698</Z>
                        <X_DOT units="km/s">2.9907104690239299</X_DOT>
                        <Y_DOT units="km/s">-6.86012109436804</Y_DOT>
                        <Z_DOT units="km/s">1.64364610827612</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:25:12.000Z</EPOCH>
                        <X units="km">-4391.8099721051603</X>
                        <Y units="km">-702.50744710240804</Y>
                        <Z units="km">5131.4124847160001</Z>
                        <X_DOT units="km/s">3.0018677547409598</X_DOT>
                        <Y_DOT units="km/s">-6.8583514258927796</Y_DOT>
                        <Z_DOT units="km/s">1.63058275732226</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:25:14.000Z</EPOCH>
                        <X units="km">-4385.7950920640396</X>
                        <Y units="km">-716.22235127072497</Y>
                        <Z units="km">5134.6605800186999</Z>
                        <X_DOT units="km/s">3.01300972994754</X_DOT>
                        <Y_DOT units="km/s">-6.8565469403767603</Y_DOT>
                        <Z_DOT units="km/s">1.6175111798221899</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:25:16.000Z</EPOCH>
                        <X units="km">-4379.7579434298304</X>
                        <Y units="km">-729.93361165892998</Y>
                        <Z units="km">5137.8825239952102</Z>
                        <X_DOT units="km/s">3.0241363384756599</X_DOT>
                        <Y_DOT units="km/s">-6.8547076473888602</Y_DOT>
                        <Z_DOT units="km/s">1.6044314422161099</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:25:18.000Z</EPOCH>
                        <X units="km">-4373.6985569919798</X>
                        <Y units="km">-743.64115866179304</Y>
                        <Z units="km">5141.0783003918104</Z>
                        <X_DOT units="km/s">3.0352475242400301</X_DOT>
                        <Y_DOT units="km/s">-6.8528335566750904</Y_DOT>
                        <Z_DOT units="km/s">1.59134361098091</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:25:20.000Z</EPOCH>
                        <X units="km">-4367.6169636520499</X>
                        <Y units="km">-757.34492269375698</Y>
                        <Z units="km">5144.2478930877296</Z>
                        <X_DOT units="km/s">3.0463432312383398</X_DOT>
                        <Y_DOT units="km/s">-6.8509246781582096</Y_DOT>
                        <Z_DOT units="km/s">1.57824775262952</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:25:22.000Z</EPOCH>
                        <X units="km">-4361.5131944234899</X>
                        <Y units="km">-771.04483418928601</Y>
                        <Z units="km">5147.3912860952796</Z>
                        <X_DOT units="km/s">3.05742340355153</X_DOT>
                        <Y_DOT units="km/s">-6.8489810219373997</Y_DOT>
                        <Z_DOT units="km/s">1.5651439337103401</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:25:24.000Z</EPOCH>
                        <X units="km">-4355.3872804315197</X>
                        <Y units="km">-784.740823603217</Y>
                        <Z units="km">5150.5084635599096</Z>
                        <X_DOT units="km/s">3.0684879853440301</X_DOT>
                        <Y_DOT units="km/s">-6.8470025982878502</Y_DOT>
                        <Z_DOT units="km/s">1.5520322208066999</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:25:26.000Z</EPOCH>
                        <X units="km">-4349.2392529129602</X>
                        <Y units="km">-798.43282141111501</Y>
                        <Z units="km">5153.5994097602597</Z>
                        <X_DOT units="km/s">3.07953692086395</X_DOT>
                        <Y_DOT units="km/s">-6.8449894176604396</Y_DOT>
                        <Z_DOT units="km/s">1.5389126805362501</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:25:28.000Z</EPOCH>
                        <X units="km">-4343.0691432160302</X>
                        <Y units="km">-812.12075810962097</Y>
                        <Z units="km">5156.6641091082502</Z>
                        <X_DOT units="km/s">3.0905701544433102</X_DOT>
                        <Y_DOT units="km/s">-6.84294149068129</Y_DOT>
                        <Z_DOT units="km/s">1.5257853795504901</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:25:30.000Z</EPOCH>
                        <X units="km">-4336.8769828002096</X>
                        <Y units="km">-825.80456421680196</Y>
                        <Z units="km">5159.7025461491103</Z>
                        <X_DOT units="km/s">3.10158763049821</X_DOT>
                        <Y_DOT units="km/s">-6.8408588281513998</Y_DOT>
                        <Z_DOT units="km/s">1.5126503845342001</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:25:32.000Z</EPOCH>
                        <X units="km">-4330.6628032360504</X>
                        <Y units="km">-839.48417027250503</Y>
                        <Z units="km">5162.7147055615096</Z>
                        <X_DOT units="km/s">3.1125892935289499</X_DOT>
                        <Y_DOT units="km/s">-6.8387414410462597</Y_DOT>
                        <Z_DOT units="km/s">1.49950776220497</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:25:34.000Z</EPOCH>
                        <X units="km">-4324.4266362050503</X>
                        <Y units="km">-853.15950683870005</Y>
                        <Z units="km">5165.7005721575497</Z>
                        <X_DOT units="km/s">3.1235750881202402</X_DOT>
                        <Y_DOT units="km/s">-6.8365893405154496</Y_DOT>
                        <Z_DOT units="km/s">1.4863575793127299</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:25:36.000Z</EPOCH>
                        <X units="km">-4318.1685134994204</X>
                        <Y units="km">-866.83050449982795</Y>
                        <Z units="km">5168.6601308829004</Z>
                        <X_DOT units="km/s">3.13454495894125</X_DOT>
                        <Y_DOT units="km/s">-6.8344025378822</Y_DOT>
                        <Z_DOT units="km/s">1.4731999026392699</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:25:38.000Z</EPOCH>
                        <X units="km">-4311.8884670219704</X>
                        <Y units="km">-880.49709386315396</Y>
                        <Z units="km">5171.5933668168</Z>
                        <X_DOT units="km/s">3.1454988507457502</X_DOT>
                        <Y_DOT units="km/s">-6.8321810446430904</Y_DOT>
                        <Z_DOT units="km/s">1.4600347989978399</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:25:40.000Z</EPOCH>
                        <X units="km">-4305.5865287858896</X>
                        <Y units="km">-894.159205559106</Y>
                        <Z units="km">5174.5002651721497</Z>
                        <X_DOT units="km/s">3.1564367083722198</X_DOT>
                        <Y_DOT units="km/s">-6.8299248724675596</Y_DOT>
                        <Z_DOT units="km/s">1.4468623352327199</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:25:42.000Z</EPOCH>
                        <X units="km">-4299.2627309146501</X>
                        <Y units="km">-907.816770241624</Y>
                        <Z units="km">5177.3808112955603</Z>
                        <X_DOT units="km/s">3.16735847674388</X_DOT>
                        <Y_DOT units="km/s">-6.8276340331975804</Y_DOT>
                        <Z_DOT units="km/s">1.4336825782188301</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:25:44.000Z</EPOCH>
                        <X units="km">-4292.9171056417499</X>
                        <Y units="km">-921.469718588506</Y>
                        <Z units="km">5180.2349906674599</Z>
                        <X_DOT units="km/s">3.1782641008687502</X_DOT>
                        <Y_DOT units="km/s">-6.8253085388472696</Y_DOT>
                        <Z_DOT units="km/s">1.42049559486137</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:25:46.000Z</EPOCH>
                        <X units="km">-4286.5496853106097</X>
                        <Y units="km">-935.11798130174702</Y>
                        <Z units="km">5183.0627889020698</Z>
                        <X_DOT units="km/s">3.1891535258397599</X_DOT>
                        <Y_DOT units="km/s">-6.8229484016024999</Y_DOT>
                        <Z_DOT units="km/s">1.4073014520954601</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:25:48.000Z</EPOCH>
                        <X units="km">-4280.1605023743796</X>
                        <Y units="km">-948.76148910788697</Y>
                        <Z units="km">5185.8641917475397</Z>
                        <X_DOT units="km/s">3.2000266968346902</X_DOT>
                        <Y_DOT units="km/s">-6.8205536338205803</Y_DOT>
                        <Z_DOT units="km/s">1.3941002168858501</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:25:50.000Z</EPOCH>
                        <X units="km">-4273.7495893957503</X>
                        <Y units="km">-962.40017275835305</Y>
                        <Z units="km">5188.63918508598</Z>
                        <X_DOT units="km/s">3.2108835591162999</X_DOT>
                        <Y_DOT units="km/s">-6.8181242480298803</Y_DOT>
                        <Z_DOT units="km/s">1.38089195622659</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:25:52.000Z</EPOCH>
                        <X units="km">-4267.3169790468301</X>
                        <Y units="km">-976.03396302979604</Y>
                        <Z units="km">5191.3877549335002</Z>
                        <X_DOT units="km/s">3.2217240580322501</X_DOT>
                        <Y_DOT units="km/s">-6.8156602569294797</Y_DOT>
                        <Z_DOT units="km/s">1.3676767371407199</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:25:54.000Z</EPOCH>
                        <X units="km">-4260.8627041089103</X>
                        <Y units="km">-989.66279072444001</Y>
                        <Z units="km">5194.1098874402896</Z>
                        <X_DOT units="km/s">3.23254813901517</X_DOT>
                        <Y_DOT units="km/s">-6.8131616733889198</Y_DOT>
                        <Z_DOT units="km/s">1.3544546266800901</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:25:56.000Z</EPOCH>
                        <X units="km">-4254.3867974723798</X>
                        <Y units="km">-1003.28658667041</Y>
                        <Z units="km">5196.8055688906898</Z>
                        <X_DOT units="km/s">3.2433557475826502</X_DOT>
                        <Y_DOT units="km/s">-6.8106285104478097</Y_DOT>
                        <Z_DOT units="km/s">1.34122569192504</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:25:58.000Z</EPOCH>
                        <X units="km">-4247.8892921364604</X>
                        <Y units="km">-1016.9052817221</Y>
                        <Z units="km">5199.4747857031998</Z>
                        <X_DOT units="km/s">3.25414682933723</X_DOT>
                        <Y_DOT units="km/s">-6.8080607813156098</Y_DOT>
                        <Z_DOT units="km/s">1.32798999998421</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:26:00.000Z</EPOCH>
                        <X units="km">-4241.3702212091102</X>
                        <Y units="km">-1030.5188067604699</Y>
                        <Z units="km">5202.1175244305896</Z>
                        <X_DOT units="km/s">3.2649213299663802</X_DOT>
                        <Y_DOT units="km/s">-6.8054584993713396</Y_DOT>
                        <Z_DOT units="km/s">1.31474761799433</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:26:02.000Z</EPOCH>
                        <X units="km">-4234.8296179068302</X>
                        <Y units="km">-1044.1270926934101</Y>
                        <Z units="km">5204.7337717599203</Z>
                        <X_DOT units="km/s">3.2756791952425299</X_DOT>
                        <Y_DOT units="km/s">-6.80282167816332</Y_DOT>
                        <Z_DOT units="km/s">1.3014986131200399</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:26:04.000Z</EPOCH>
                        <X units="km">-4228.2675155544803</X>
                        <Y units="km">-1057.7300704560801</Y>
                        <Z units="km">5207.32351451261</Z>
                        <X_DOT units="km/s">3.2864203710230302</X_DOT>
                        <Y_DOT units="km/s">-6.8001503314089504</Y_DOT>
                        <Z_DOT units="km/s">1.2882430525537001</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:26:06.000Z</EPOCH>
                        <X units="km">-4221.6839475851102</X>
                        <Y units="km">-1071.32767101126</Y>
                        <Z units="km">5209.8867396444903</Z>
                        <X_DOT units="km/s">3.2971448032501498</X_DOT>
                        <Y_DOT units="km/s">-6.7974444729945001</Y_DOT>
                        <Z_DOT units="km/s">1.27498100351525</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:26:08.000Z</EPOCH>
                        <X units="km">-4215.0789475398296</X>
                        <Y units="km">-1084.91982534965</Y>
                        <Z units="km">5212.4234342458503</Z>
                        <X_DOT units="km/s">3.3078524379510901</X_DOT>
                        <Y_DOT units="km/s">-6.7947041169749198</Y_DOT>
                        <Z_DOT units="km/s">1.26171253325206</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:26:10.000Z</EPOCH>
                        <X units="km">-4208.4525490675796</X>
                        <Y units="km">-1098.50646449024</Y>
                        <Z units="km">5214.9335855415302</Z>
                        <X_DOT units="km/s">3.3185432212379302</X_DOT>
                        <Y_DOT units="km/s">-6.7919292775736402</Y_DOT>
                        <Z_DOT units="km/s">1.2484377090387899</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:26:12.000Z</EPOCH>
                        <X units="km">-4201.80478592502</X>
                        <Y units="km">-1112.0875194806199</Y>
                        <Z units="km">5217.4171808909095</Z>
                        <X_DOT units="km/s">3.3292170993077099</X_DOT>
                        <Y_DOT units="km/s">-6.7891199691824902</Y_DOT>
                        <Z_DOT units="km/s">1.2351565981772701</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:26:14.000Z</EPOCH>
                        <X units="km">-4195.1356919763102</X>
                        <Y units="km">-1125.6629213973499</Y>
                        <Z units="km">5219.8742077880197</Z>
                        <X_DOT units="km/s">3.3398740184423499</X_DOT>
                        <Y_DOT units="km/s">-6.7862762063614896</Y_DOT>
                        <Z_DOT units="km/s">1.22186926799644</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:26:16.000Z</EPOCH>
                        <X units="km">-4188.44530119297</X>
                        <Y units="km">-1139.23260134626</Y>
                        <Z units="km">5222.3046538615899</Z>
                        <X_DOT units="km/s">3.3505139250087201</X_DOT>
                        <Y_DOT units="km/s">-6.7833980038388004</Y_DOT>
                        <Z_DOT units="km/s">1.20857578585215</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:26:18.000Z</EPOCH>
                        <X units="km">-4181.7336476536902</X>
                        <Y units="km">-1152.79649046283</Y>
                        <Z units="km">5224.7085068750403</Z>
                        <X_DOT units="km/s">3.3611367654586699</X_DOT>
                        <Y_DOT units="km/s">-6.7804853765106099</Y_DOT>
                        <Z_DOT units="km/s">1.19527621912717</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:26:20.000Z</EPOCH>
                        <X units="km">-4175.0007655441896</X>
                        <Y units="km">-1166.3545199124701</Y>
                        <Z units="km">5227.0857547266496</Z>
                        <X_DOT units="km/s">3.37174248632902</X_DOT>
                        <Y_DOT units="km/s">-6.7775383394410804</Y_DOT>
                        <Z_DOT units="km/s">1.18197063523104</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:26:22.000Z</EPOCH>
                        <X units="km">-4168.2466891570102</X>
                        <Y units="km">-1179.9066208909101</Y>
                        <Z units="km">5229.4363854494804</Z>
                        <X_DOT units="km/s">3.38233103424162</X_DOT>
                        <Y_DOT units="km/s">-6.7745569078622898</Y_DOT>
                        <Z_DOT units="km/s">1.1686591015999901</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:26:24.000Z</EPOCH>
                        <X units="km">-4161.4714528913901</X>
                        <Y units="km">-1193.45272462451</Y>
                        <Z units="km">5231.7603872115296</Z>
                        <X_DOT units="km/s">3.3929023559034301</X_DOT>
                        <Y_DOT units="km/s">-6.77154109717421</Y_DOT>
                        <Z_DOT units="km/s">1.1553416856969101</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:26:26.000Z</EPOCH>
                        <X units="km">-4154.6750912530397</X>
                        <Y units="km">-1206.9927623705801</Y>
                        <Z units="km">5234.0577483157404</Z>
                        <X_DOT units="km/s">3.40345639810654</X_DOT>
                        <Y_DOT units="km/s">-6.7684909229447001</Y_DOT>
                        <Z_DOT units="km/s">1.1420184550112</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:26:28.000Z</EPOCH>
                        <X units="km">-4147.8576388540196</X>
                        <Y units="km">-1220.5266654177501</Y>
                        <Z units="km">5236.3284572000603</Z>
                        <X_DOT units="km/s">3.4139931077283001</X_DOT>
                        <Y_DOT units="km/s">-6.7654064009095203</Y_DOT>
                        <Z_DOT units="km/s">1.1286894770587399</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:26:30.000Z</EPOCH>
                        <X units="km">-4141.0191304125401</X>
                        <Y units="km">-1234.0543650862801</Y>
                        <Z units="km">5238.5725024374997</Z>
                        <X_DOT units="km/s">3.4245124317313498</X_DOT>
                        <Y_DOT units="km/s">-6.7622875469723596</Y_DOT>
                        <Z_DOT units="km/s">1.1153548193818199</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:26:32.000Z</EPOCH>
                        <X units="km">-4134.1596007528096</X>
                        <Y units="km">-1247.5757927284101</Y>
                        <Z units="km">5240.7898727361498</Z>
                        <X_DOT units="km/s">3.4350143171637901</X_DOT>
                        <Y_DOT units="km/s">-6.7591343772048704</Y_DOT>
                        <Z_DOT units="km/s">1.1020145495489999</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:26:34.000Z</EPOCH>
                        <X units="km">-4127.2790848048498</X>
                        <Y units="km">-1261.0908797287</Y>
                        <Z units="km">5242.9805569393202</Z>
                        <X_DOT units="km/s">3.4454987111592601</X_DOT>
                        <Y_DOT units="km/s">-6.75594690784673</Y_DOT>
                        <Z_DOT units="km/s">1.0886687351551201</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:26:36.000Z</EPOCH>
                        <X units="km">-4120.3776176043202</X>
                        <Y units="km">-1274.5995575043401</Y>
                        <Z units="km">5245.1445440254802</Z>
                        <X_DOT units="km/s">3.45596556093711</X_DOT>
                        <Y_DOT units="km/s">-6.7527251553057397</Y_DOT>
                        <Z_DOT units="km/s">1.0753174438210999</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:26:38.000Z</EPOCH>
                        <X units="km">-4113.4552342923798</X>
                        <Y units="km">-1288.10175750552</Y>
                        <Z units="km">5247.2818231084002</Z>
                        <X_DOT units="km/s">3.4664148138024902</X_DOT>
                        <Y_DOT units="km/s">-6.7494691361578703</Y_DOT>
                        <Z_DOT units="km/s">1.06196074319395</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:26:40.000Z</EPOCH>
                        <X units="km">-4106.5119701154599</X>
                        <Y units="km">-1301.5974112157301</Y>
                        <Z units="km">5249.3923834371699</Z>
                        <X_DOT units="km/s">3.47684641714662</X_DOT>
                        <Y_DOT units="km/s">-6.7461788671474103</Y_DOT>
                        <Z_DOT units="km/s">1.0485987009466</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:26:42.000Z</EPOCH>
                        <X units="km">-4099.5478604251502</X>
                        <Y units="km">-1315.0864501521401</Y>
                        <Z units="km">5251.4762143962398</Z>
                        <X_DOT units="km/s">3.4872603184468498</X_DOT>
                        <Y_DOT units="km/s">-6.7428543651870303</Y_DOT>
                        <Z_DOT units="km/s">1.0352313847778101</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:26:44.000Z</EPOCH>
                        <X units="km">-4092.5629406779999</X>
                        <Y units="km">-1328.56880586589</Y>
                        <Z units="km">5253.5333055054898</Z>
                        <X_DOT units="km/s">3.4976564652669899</X_DOT>
                        <Y_DOT units="km/s">-6.7394956473579501</Y_DOT>
                        <Z_DOT units="km/s">1.0218588624120899</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:26:46.000Z</EPOCH>
                        <X units="km">-4085.5572464353099</X>
                        <Y units="km">-1342.0444099424799</Y>
                        <Z units="km">5255.5636464202598</Z>
                        <X_DOT units="km/s">3.5080348052574202</X_DOT>
                        <Y_DOT units="km/s">-6.7361027309100301</Y_DOT>
                        <Z_DOT units="km/s">1.00848120159949</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:26:48.000Z</EPOCH>
                        <X units="km">-4078.5308133630301</X>
                        <Y units="km">-1355.5131940020599</Y>
                        <Z units="km">5257.56722693144</Z>
                        <X_DOT units="km/s">3.51839528615539</X_DOT>
                        <Y_DOT units="km/s">-6.7326756332619402</Y_DOT>
                        <Z_DOT units="km/s">0.99509847011554997</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:26:50.000Z</EPOCH>
                        <X units="km">-4071.4836772315298</X>
                        <Y units="km">-1368.97508969979</Y>
                        <Z units="km">5259.5440369654698</Z>
                        <X_DOT units="km/s">3.52873785578524</X_DOT>
                        <Y_DOT units="km/s">-6.7292143720012598</Y_DOT>
                        <Z_DOT units="km/s">0.98171073576108003</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:26:52.000Z</EPOCH>
                        <X units="km">-4064.41587391546</X>
                        <Y units="km">-1382.4300287261599</Y>
                        <Z units="km">5261.4940665844497</Z>
                        <X_DOT units="km/s">3.5390624620586499</X_DOT>
                        <Y_DOT units="km/s">-6.7257189648846802</Y_DOT>
                        <Z_DOT units="km/s">0.96831806636204998</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:26:54.000Z</EPOCH>
                        <X units="km">-4057.3274393935399</X>
                        <Y units="km">-1395.8779428073699</Y>
                        <Z units="km">5263.4173059861296</Z>
                        <X_DOT units="km/s">3.5493690529749902</X_DOT>
                        <Y_DOT units="km/s">-6.7221894298381102</Y_DOT>
                        <Z_DOT units="km/s">0.95492052976938002</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:26:56.000Z</EPOCH>
                        <X units="km">-4050.2184097484101</X>
                        <Y units="km">-1409.3187637056201</Y>
                        <Z units="km">5265.3137455039796</Z>
                        <X_DOT units="km/s">3.5596575766215199</X_DOT>
                        <Y_DOT units="km/s">-6.7186257849568403</Y_DOT>
                        <Z_DOT units="km/s">0.94151819385877999</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:26:58.000Z</EPOCH>
                        <X units="km">-4043.0888211664501</X>
                        <Y units="km">-1422.7524232194801</Y>
                        <Z units="km">5267.1833756072801</Z>
                        <X_DOT units="km/s">3.5699279811737799</X_DOT>
                        <Y_DOT units="km/s">-6.7150280485057197</Y_DOT>
                        <Z_DOT units="km/s">0.92811112653051997</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:27:00.000Z</EPOCH>
                        <X units="km">-4035.9387099375999</X>
                        <Y units="km">-1436.1788531842101</Y>
                        <Z units="km">5269.0261869011101</Z>
                        <X_DOT units="km/s">3.5801802148958601</X_DOT>
                        <Y_DOT units="km/s">-6.7113962389192601</Y_DOT>
                        <Z_DOT units="km/s">0.91469939570922998</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:27:02.000Z</EPOCH>
                        <X units="km">-4028.76811245519</X>
                        <Y units="km">-1449.5979854721299</Y>
                        <Z units="km">5270.8421701264197</Z>
                        <X_DOT units="km/s">3.5904142261407799</X_DOT>
                        <Y_DOT units="km/s">-6.7077303748018302</Y_DOT>
                        <Z_DOT units="km/s">0.90128306934365998</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:27:04.000Z</EPOCH>
                        <X units="km">-4021.5770652157298</X>
                        <Y units="km">-1463.00975199291</Y>
                        <Z units="km">5272.6313161601001</Z>
                        <X_DOT units="km/s">3.6006299633508001</X_DOT>
                        <Y_DOT units="km/s">-6.7040304749277597</Y_DOT>
                        <Z_DOT units="km/s">0.88786221540648003</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:27:06.000Z</EPOCH>
                        <X units="km">-4014.36560481879</X>
                        <Y units="km">-1476.4140846939599</Y>
                        <Z units="km">5274.3936160149997</Z>
                        <X_DOT units="km/s">3.6108273750578102</X_DOT>
                        <Y_DOT units="km/s">-6.7002965582415301</Y_DOT>
                        <Z_DOT units="km/s">0.87443690189392997</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:27:08.000Z</EPOCH>
                        <X units="km">-4007.1337679667599</X>
                        <Y units="km">-1489.8109155607401</Y>
                        <Z units="km">5276.1290608399704</Z>
                        <X_DOT units="km/s">3.62100640988371</X_DOT>
                        <Y_DOT units="km/s">-6.6965286438578504</Y_DOT>
                        <Z_DOT units="km/s">0.86100719682565996</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:27:10.000Z</EPOCH>
                        <X units="km">-3999.8815914646998</X>
                        <Y units="km">-1503.20017661712</Y>
                        <Z units="km">5277.8376419199603</Z>
                        <X_DOT units="km/s">3.6311670165407599</X_DOT>
                        <Y_DOT units="km/s">-6.6927267510618398</Y_DOT>
                        <Z_DOT units="km/s">0.84757316824433004</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:27:12.000Z</EPOCH>
                        <X units="km">-3992.6091122201701</X>
                        <Y units="km">-1516.5817999256799</Y>
                        <Z units="km">5279.5193506759897</Z>
                        <X_DOT units="km/s">3.6413091438320002</X_DOT>
                        <Y_DOT units="km/s">-6.6888908993090901</Y_DOT>
                        <Z_DOT units="km/s">0.83413488421540005</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:27:14.000Z</EPOCH>
                        <X units="km">-3985.3163672430201</X>
                        <Y units="km">-1529.95571758813</Y>
                        <Z units="km">5281.1741786652501</Z>
                        <X_DOT units="km/s">3.6514327406516598</X_DOT>
                        <Y_DOT units="km/s">-6.6850211082258202</Y_DOT>
                        <Z_DOT units="km/s">0.82069241282676997</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:27:16.000Z</EPOCH>
                        <X units="km">-3978.0033936452301</X>
                        <Y units="km">-1543.32186174556</Y>
                        <Z units="km">5282.80211758113</Z>
                        <X_DOT units="km/s">3.6615377559855502</X_DOT>
                        <Y_DOT units="km/s">-6.6811173976089702</Y_DOT>
                        <Z_DOT units="km/s">0.80724582218843999</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:27:18.000Z</EPOCH>
                        <X units="km">-3970.6702286406899</X>
                        <Y units="km">-1556.6801645788501</Y>
                        <Z units="km">5284.4031592532501</Z>
                        <X_DOT units="km/s">3.6716241389114899</X_DOT>
                        <Y_DOT units="km/s">-6.6771797874262697</Y_DOT>
                        <Z_DOT units="km/s">0.79379518043219</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:27:20.000Z</EPOCH>
                        <X units="km">-3963.3169095450698</X>
                        <Y units="km">-1570.0305583089801</Y>
                        <Z units="km">5285.9772956475399</Z>
                        <X_DOT units="km/s">3.6816918385997099</X_DOT>
                        <Y_DOT units="km/s">-6.6732082978163101</Y_DOT>
                        <Z_DOT units="km/s">0.78034055571123995</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:27:22.000Z</EPOCH>
                        <X units="km">-3955.9434737756101</X>
                        <Y units="km">-1583.3729751973699</Y>
                        <Z units="km">5287.5245188662402</Z>
                        <X_DOT units="km/s">3.69174080431333</X_DOT>
                        <Y_DOT units="km/s">-6.6692029490886497</Y_DOT>
                        <Z_DOT units="km/s">0.76688201619982999</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:27:24.000Z</EPOCH>
                        <X units="km">-3948.5499588509001</X>
                        <Y units="km">-1596.70734754624</Y>
                        <Z units="km">5289.0448211479497</Z>
                        <X_DOT units="km/s">3.7017709854087402</X_DOT>
                        <Y_DOT units="km/s">-6.66516376172381</Y_DOT>
                        <Z_DOT units="km/s">0.75341963009288004</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:27:26.000Z</EPOCH>
                        <X units="km">-3941.1364023907499</X>
                        <Y units="km">-1610.0336076989299</Y>
                        <Z units="km">5290.5381948676904</Z>
                        <X_DOT units="km/s">3.7117823313360701</X_DOT>
                        <Y_DOT units="km/s">-6.6610907563733699</Y_DOT>
                        <Z_DOT units="km/s">0.73995346560560005</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:27:28.000Z</EPOCH>
                        <X units="km">-3933.7028421159798</X>
                        <Y units="km">-1623.3516880402799</Y>
                        <Z units="km">5292.0046325369403</Z>
                        <X_DOT units="km/s">3.7217747916395898</X_DOT>
                        <Y_DOT units="km/s">-6.6569839538599203</Y_DOT>
                        <Z_DOT units="km/s">0.72648359097306003</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:27:28.908Z</EPOCH>
                        <X units="km">-3930.3214135304602</X>
                        <Y units="km">-1629.3953784739299</Y>
                        <Z units="km">5292.66150279044</Z>
                        <X_DOT units="km/s">3.7263051216853298</X_DOT>
                        <Y_DOT units="km/s">-6.6551083161898203</Y_DOT>
                        <Z_DOT units="km/s">0.72036706175751997</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:31:28.908Z</EPOCH>
                        <X units="km">-2904.0942386760198</X>
                        <Y units="km">-3148.0486868584198</Y>
                        <Z units="km">5270.6454540704899</Z>
                        <X_DOT units="km/s">4.77339361888383</X_DOT>
                        <Y_DOT units="km/s">-5.92319636664394</Y_DOT>
                        <Z_DOT units="km/s">-0.90264450588703005</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:35:28.908Z</EPOCH>
                        <X units="km">-1666.90230911103</X>
                        <Y units="km">-4438.0277276905899</Y>
                        <Z units="km">4864.6690466273403</Z>
                        <X_DOT units="km/s">5.4736825469675203</X_DOT>
                        <Y_DOT units="km/s">-4.7610435302795802</Y_DOT>
                        <Z_DOT units="km/s">-2.45984436453285</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:39:28.908Z</EPOCH>
                        <X units="km">-308.61087531133398</X>
                        <Y units="km">-5405.5778615461304</Y>
                        <Z units="km">4104.2602605726197</Z>
                        <X_DOT units="km/s">5.7763802114407596</X_DOT>
                        <Y_DOT units="km/s">-3.2525978401192202</Y_DOT>
                        <Z_DOT units="km/s">-3.8382152510999901</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:43:28.908Z</EPOCH>
                        <X units="km">1072.0954707241101</X>
                        <Y units="km">-5980.2640541607198</Y>
                        <Z units="km">3044.7186803312102</Z>
                        <X_DOT units="km/s">5.6592882087998699</X_DOT>
                        <Y_DOT units="km/s">-1.50710798717828</Y_DOT>
                        <Z_DOT units="km/s">-4.9373455425474999</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:47:28.908Z</EPOCH>
                        <X units="km">2374.8415622152302</X>
                        <Y units="km">-6120.1491690316498</Y>
                        <Z units="km">1763.1761424976401</Z>
                        <X_DOT units="km/s">5.1306374167711999</X_DOT>
                        <Y_DOT units="km/s">0.34859743936706</Y_DOT>
                        <Z_DOT units="km/s">-5.6768300135561001</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:51:28.908Z</EPOCH>
                        <X units="km">3504.87458317546</X>
                        <Y units="km">-5814.95600452486</Y>
                        <Z units="km">353.03865846798101</Z>
                        <X_DOT units="km/s">4.2288318439078099</X_DOT>
                        <Y_DOT units="km/s">2.1791212502759398</Y_DOT>
                        <Z_DOT units="km/s">-6.0023637960394698</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:55:28.908Z</EPOCH>
                        <X units="km">4380.0485602950803</X>
                        <Y units="km">-5086.9229429605703</Y>
                        <Z units="km">-1082.8538213121701</Z>
                        <X_DOT units="km/s">3.01988356105038</X_DOT>
                        <Y_DOT units="km/s">3.8506450330446498</Y_DOT>
                        <Z_DOT units="km/s">-5.8901818614974699</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T01:59:28.908Z</EPOCH>
                        <X units="km">4936.8949056214597</X>
                        <Y units="km">-3989.1796080365998</Y>
                        <Z units="km">-2439.8394930439899</Z>
                        <X_DOT units="km/s">1.5924211185141599</X_DOT>
                        <Y_DOT units="km/s">5.2412164774205996</Y_DOT>
                        <Z_DOT units="km/s">-5.3489513196077896</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T02:03:28.908Z</EPOCH>
                        <X units="km">5135.25974513437</X>
                        <Y units="km">-2601.7574272064498</Y>
                        <Z units="km">-3619.17319748413</Z>
                        <X_DOT units="km/s">0.05082833246422</X_DOT>
                        <Y_DOT units="km/s">6.2500154497971003</Y_DOT>
                        <Z_DOT units="km/s">-4.4189519640973201</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T02:07:28.908Z</EPOCH>
                        <X units="km">4961.1287047916003</X>
                        <Y units="km">-1025.5954401609799</Y>
                        <Z units="km">-4535.2499567377699</Z>
                        <X_DOT units="km/s">-1.49283310036965</X_DOT>
                        <Y_DOT units="km/s">6.8046414762405298</Y_DOT>
                        <Z_DOT units="km/s">-3.1686340426458899</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T02:11:28.908Z</EPOCH>
                        <X units="km">4427.4745282035501</X>
                        <Y units="km">624.90478625183403</Y>
                        <Z units="km">-5121.7404171524304</Z>
                        <X_DOT units="km/s">-2.9270949696347399</X_DOT>
                        <Y_DOT units="km/s">6.8658831531028701</Y_DOT>
                        <Z_DOT units="km/s">-1.6891334249896199</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T02:15:28.908Z</EPOCH>
                        <X units="km">3573.16252684551</X>
                        <Y units="km">2230.1550421922998</Y>
                        <Z units="km">-5336.23891265986</Z>
                        <X_DOT units="km/s">-4.1488812236268799</X_DOT>
                        <Y_DOT units="km/s">6.4298916601610596</Y_DOT>
                        <Z_DOT units="km/s">-0.087474922373179997</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T02:19:28.908Z</EPOCH>
                        <X units="km">2460.0860344702</X>
                        <Y units="km">3673.8956879337502</Y>
                        <Z units="km">-5163.1867686761098</Z>
                        <X_DOT units="km/s">-5.07044457330041</X_DOT>
                        <Y_DOT units="km/s">5.5280406229552597</Y_DOT>
                        <Z_DOT units="km/s">1.5209348737447701</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T02:23:28.908Z</EPOCH>
                        <X units="km">1168.76628416322</X>
                        <Y units="km">4851.41488105187</Y>
                        <Z units="km">-4614.9498492251396</Z>
                        <X_DOT units="km/s">-5.6251636777560403</X_DOT>
                        <Y_DOT units="km/s">4.2246710495946704</Y_DOT>
                        <Z_DOT units="km/s">3.0200909458042902</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T02:27:28.908Z</EPOCH>
                        <X units="km">-207.30594340105</X>
                        <Y units="km">5677.0160238670096</Y>
                        <Z units="km">-3731.0218075818402</Z>
                        <X_DOT units="km/s">-5.7722743061920596</X_DOT>
                        <Y_DOT units="km/s">2.6130430956079</Y_DOT>
                        <Z_DOT units="km/s">4.3012648309103696</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T02:31:28.908Z</EPOCH>
                        <X units="km">-1568.29638584892</X>
                        <Y units="km">6090.2565287023399</Y>
                        <Z units="km">-2575.3390518155002</Z>
                        <X_DOT units="km/s">-5.5000447807370696</X_DOT>
                        <Y_DOT units="km/s">0.80918889520971005</Y_DOT>
                        <Z_DOT units="km/s">5.2707212190358002</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T02:35:28.908Z</EPOCH>
                        <X units="km">-2815.19732751521</X>
                        <Y units="km">6060.5155046951004</Y>
                        <Z units="km">-1231.8249934784301</Z>
                        <X_DOT units="km/s">-4.8271852376846498</X_DOT>
                        <Y_DOT units="km/s">-1.05587498089565</Y_DOT>
                        <Z_DOT units="km/s">5.85674623814905</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T02:39:28.908Z</EPOCH>
                        <X units="km">-3857.0941492662701</X>
                        <Y units="km">5589.4677722526803</Y>
                        <Z units="km">201.62985016488599</Z>
                        <X_DOT units="km/s">-3.80208030008398</X_DOT>
                        <Y_DOT units="km/s">-2.8457109571845201</Y_DOT>
                        <Z_DOT units="km/s">6.0154699159516003</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T02:43:28.908Z</EPOCH>
                        <X units="km">-4617.9457723676096</X>
                        <Y units="km">4711.1547144403203</Y>
                        <Z units="km">1620.34954386135</Z>
                        <X_DOT units="km/s">-2.4995504177530998</X_DOT>
                        <Y_DOT units="km/s">-4.4288038332035304</Y_DOT>
                        <Z_DOT units="km/s">5.7346581478177301</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T02:47:28.908Z</EPOCH>
                        <X units="km">-5042.2964955261996</X>
                        <Y units="km">3489.5467142091502</Y>
                        <Z units="km">2920.6683457322301</Z>
                        <X_DOT units="km/s">-1.0151905375359001</X_DOT>
                        <Y_DOT units="km/s">-5.6889051762613798</Y_DOT>
                        <Z_DOT units="km/s">5.0349208726817896</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T02:51:28.908Z</EPOCH>
                        <X units="km">-5099.3871198655097</X>
                        <Y units="km">2013.7647470426</Y>
                        <Z units="km">4007.6642321773602</Z>
                        <X_DOT units="km/s">0.54213710121018999</X_DOT>
                        <Y_DOT units="km/s">-6.5339949515861697</Y_DOT>
                        <Z_DOT units="km/s">3.9679977525525199</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T02:55:28.908Z</EPOCH>
                        <X units="km">-4785.3386813391498</X>
                        <Y units="km">391.40708226492899</Y>
                        <Z units="km">4802.16299671258</Z>
                        <X_DOT units="km/s">2.0587255965697899</X_DOT>
                        <Y_DOT units="km/s">-6.90302788674677</Y_DOT>
                        <Z_DOT units="km/s">2.6124638062188401</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T02:59:28.908Z</EPOCH>
                        <X units="km">-4123.3004525516699</X>
                        <Y units="km">-1259.4216772632401</Y>
                        <Z units="km">5246.4632028959104</Z>
                        <X_DOT units="km/s">3.4244358339271601</X_DOT>
                        <Y_DOT units="km/s">-6.7699485265696104</Y_DOT>
                        <Z_DOT units="km/s">1.0675664666197999</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T03:03:28.908Z</EPOCH>
                        <X units="km">-3161.6196036598299</X>
                        <Y units="km">-2818.7305082534499</Y>
                        <Z units="km">5308.4238119510801</Z>
                        <X_DOT units="km/s">4.5406283555953797</X_DOT>
                        <Y_DOT units="km/s">-6.1450814704336896</Y_DOT>
                        <Z_DOT units="km/s">-0.55429042512578997</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T03:07:28.908Z</EPOCH>
                        <X units="km">-1970.2624310690301</X>
                        <Y units="km">-4173.2722467845097</Y>
                        <Z units="km">4983.66157603183</Z>
                        <X_DOT units="km/s">5.3268172301820904</X_DOT>
                        <Y_DOT units="km/s">-5.0739304310172502</Y_DOT>
                        <Z_DOT units="km/s">-2.1355226872556701</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T03:11:28.908Z</EPOCH>
                        <X units="km">-635.76857784204697</X>
                        <Y units="km">-5224.6361037104198</Y>
                        <Z units="km">4295.8222913179698</Z>
                        <X_DOT units="km/s">5.7261638874094798</X_DOT>
                        <Y_DOT units="km/s">-3.63390787485441</Y_DOT>
                        <Z_DOT units="km/s">-3.56150166913155</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T03:15:28.908Z</EPOCH>
                        <X units="km">744.92911533693996</X>
                        <Y units="km">-5896.3137077502497</Y>
                        <Z units="km">3294.9103878026199</Z>
                        <X_DOT units="km/s">5.7094366478093201</X_DOT>
                        <Y_DOT units="km/s">-1.9291221059601</Y_DOT>
                        <Z_DOT units="km/s">-4.7284782094142903</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T03:19:28.908Z</EPOCH>
                        <X units="km">2071.4628365264198</X>
                        <Y units="km">-6139.3099814509596</Y>
                        <Z units="km">2053.7673160101099</Z>
                        <X_DOT units="km/s">5.2775053540531998</X_DOT>
                        <Y_DOT units="km/s">-0.083391309352349993</Y_DOT>
                        <Z_DOT units="km/s">-5.5511088455189004</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T03:23:28.908Z</EPOCH>
                        <X units="km">3247.3447901674699</X>
                        <Y units="km">-5935.8318672330697</Y>
                        <Z units="km">662.83674381878495</Z>
                        <X_DOT units="km/s">4.4616886583959596</X_DOT>
                        <Y_DOT units="km/s">1.7686861460601599</Y_DOT>
                        <Z_DOT units="km/s">-5.9690121605476101</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T03:27:28.908Z</EPOCH>
                        <X units="km">4187.0705275647497</X>
                        <Y units="km">-5300.6870719990902</Y>
                        <Z units="km">-776.44488722129904</Z>
                        <X_DOT units="km/s">3.3216444967408099</X_DOT>
                        <Y_DOT units="km/s">3.4917526076248699</Y_DOT>
                        <Z_DOT units="km/s">-5.9515838235797798</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T03:31:28.908Z</EPOCH>
                        <X units="km">4822.4368445003302</X>
                        <Y units="km">-4280.2266257241999</Y>
                        <Z units="km">-2159.1423961471</Z>
                        <X_DOT units="km/s">1.9409686335249801</X_DOT>
                        <Y_DOT units="km/s">4.9600128705633901</Y_DOT>
                        <Z_DOT units="km/s">-5.5004660902729503</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T03:35:28.908Z</EPOCH>
                        <X units="km">5107.5431034968697</X>
                        <Y units="km">-2948.8723122172</Y>
                        <Z units="km">-3384.5867899846298</Z>
                        <X_DOT units="km/s">0.42070992899597998</X_DOT>
                        <Y_DOT units="km/s">6.0667942225902998</Y_DOT>
                        <Z_DOT units="km/s">-4.64930928301556</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T03:39:28.908Z</EPOCH>
                        <X units="km">5022.0638899970199</X>
                        <Y units="km">-1403.5439881342299</Y>
                        <Z units="km">-4363.7690734512498</Z>
                        <X_DOT units="km/s">-1.12842985672718</X_DOT>
                        <Y_DOT units="km/s">6.7324355192635101</Y_DOT>
                        <Z_DOT units="km/s">-3.4609334236290699</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T03:43:28.908Z</EPOCH>
                        <X units="km">4572.56614262537</X>
                        <Y units="km">243.532080338866</Y>
                        <Z units="km">-5025.7544589371601</Z>
                        <X_DOT units="km/s">-2.5944256812109798</X_DOT>
                        <Y_DOT units="km/s">6.9096986911157003</Y_DOT>
                        <Z_DOT units="km/s">-2.0221381124775899</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T03:47:28.908Z</EPOCH>
                        <X units="km">3791.86209260122</X>
                        <Y units="km">1872.9769191038299</Y>
                        <Z units="km">-5322.6732947106202</Z>
                        <X_DOT units="km/s">-3.8718512836353498</X_DOT>
                        <Y_DOT units="km/s">6.5864724777765797</Y_DOT>
                        <Z_DOT units="km/s">-0.43715092353162999</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T03:51:28.908Z</EPOCH>
                        <X units="km">2736.5543831722698</X>
                        <Y units="km">3366.7797716037098</Y>
                        <Z units="km">-5233.0257919512796</Z>
                        <X_DOT units="km/s">-4.8689816668360102</X_DOT>
                        <Y_DOT units="km/s">5.7861433606501897</Y_DOT>
                        <Z_DOT units="km/s">1.1797711560353801</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T03:55:28.908Z</EPOCH>
                        <X units="km">1482.9932879995499</X>
                        <Y units="km">4616.6484298901596</Y>
                        <Z units="km">-4763.1671394581599</Z>
                        <X_DOT units="km/s">-5.5139111679274304</X_DOT>
                        <Y_DOT units="km/s">4.5658551572687402</Y_DOT>
                        <Z_DOT units="km/s">2.7120800550530002</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T03:59:28.908Z</EPOCH>
                        <X units="km">121.902836054917</X>
                        <Y units="km">5531.7014625970996</Y>
                        <Z units="km">-3946.9070194995802</Z>
                        <X_DOT units="km/s">-5.7594665669978697</X_DOT>
                        <Y_DOT units="km/s">3.01278374897031</Y_DOT>
                        <Z_DOT units="km/s">4.0488380279527396</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T04:03:28.908Z</EPOCH>
                        <X units="km">-1248.0123668056599</X>
                        <Y units="km">6045.0501758315404</Y>
                        <Z units="km">-2843.2354284169701</Z>
                        <X_DOT units="km/s">-5.5868112560510603</X_DOT>
                        <Y_DOT units="km/s">1.2386034213825701</Y_DOT>
                        <Z_DOT units="km/s">5.0924052975972902</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T04:07:28.908Z</EPOCH>
                        <X units="km">-2527.14779706431</X>
                        <Y units="km">6118.8130074143701</Y>
                        <Z units="km">-1532.24268552733</Z>
                        <X_DOT units="km/s">-5.0074287174482501</X_DOT>
                        <Y_DOT units="km/s">-0.62804550681136995</Y_DOT>
                        <Z_DOT units="km/s">5.7657475486698004</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T04:11:28.908Z</EPOCH>
                        <X units="km">-3622.28349586186</X>
                        <Y units="km">5747.1058054754003</Y>
                        <Z units="km">-109.396792290326</Z>
                        <X_DOT units="km/s">-4.0627841912318203</X_DOT>
                        <Y_DOT units="km/s">-2.4508079743239199</Y_DOT>
                        <Z_DOT units="km/s">6.0186303511674302</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T04:15:28.908Z</EPOCH>
                        <X units="km">-4453.5054655882304</X>
                        <Y units="km">4956.6770677722498</Y>
                        <Z units="km">1321.4365455611</Z>
                        <X_DOT units="km/s">-2.8216550472673498</X_DOT>
                        <Y_DOT units="km/s">-4.0958544987356502</Y_DOT>
                        <Z_DOT units="km/s">5.83182567736963</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T04:19:28.908Z</EPOCH>
                        <X units="km">-4960.19906546939</X>
                        <Y units="km">3805.0430698170499</Y>
                        <Z units="km">2655.70607468857</Z>
                        <X_DOT units="km/s">-1.37505069071714</X_DOT>
                        <Y_DOT units="km/s">-5.4423114643661403</Y_DOT>
                        <Z_DOT units="km/s">5.2189174303516399</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T04:23:28.908Z</EPOCH>
                        <X units="km">-5105.5648284766803</X>
                        <Y units="km">2376.2144668655901</Y>
                        <Z units="km">3795.9792537737198</Z>
                        <X_DOT units="km/s">0.17088505106516999</X_DOT>
                        <Y_DOT units="km/s">-6.3916846319318097</Y_DOT>
                        <Z_DOT units="km/s">4.2252262901189903</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T04:27:28.908Z</EPOCH>
                        <X units="km">-4879.2748223594899</X>
                        <Y units="km">774.39675428068495</Y>
                        <Z units="km">4659.1550882314596</Z>
                        <X_DOT units="km/s">1.70312041577694</X_DOT>
                        <Y_DOT units="km/s">-6.8751898520229897</Y_DOT>
                        <Z_DOT units="km/s">2.9240318245469301</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T04:31:28.908Z</EPOCH>
                        <X units="km">-4298.1005885645</X>
                        <Y units="km">-883.75794474687302</Y>
                        <Z units="km">5182.5032938132699</Z>
                        <X_DOT units="km/s">3.11025761656661</X_DOT>
                        <Y_DOT units="km/s">-6.85843146909375</Y_DOT>
                        <Z_DOT units="km/s">1.41069881699851</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T04:35:28.908Z</EPOCH>
                        <X units="km">-3404.5443438561601</X>
                        <Y units="km">-2477.6870927080399</Y>
                        <Z units="km">5328.1226781075402</Z>
                        <X_DOT units="km/s">4.2905400992188403</X_DOT>
                        <Y_DOT units="km/s">-6.3433311495274296</Y_DOT>
                        <Z_DOT units="km/s">-0.20450370237574</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T04:39:28.908Z</EPOCH>
                        <X units="km">-2263.6586671803102</X>
                        <Y units="km">-3891.6148963023102</Y>
                        <Z units="km">5085.5687989898597</Z>
                        <X_DOT units="km/s">5.1588576767143204</X_DOT>
                        <Y_DOT units="km/s">-5.36756221678122</Y_DOT>
                        <Z_DOT units="km/s">-1.80440414563438</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T04:43:28.908Z</EPOCH>
                        <X units="km">-958.33939351269998</X>
                        <Y units="km">-5022.83667051663</Y>
                        <Z units="km">4472.5352130369201</Z>
                        <X_DOT units="km/s">5.6524912759072796</X_DOT>
                        <Y_DOT units="km/s">-4.0017369790010697</Y_DOT>
                        <Z_DOT units="km/s">-3.2730335189744202</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T04:47:28.908Z</EPOCH>
                        <X units="km">416.609734505603</X>
                        <Y units="km">-5789.08412735811</Y>
                        <Z units="km">3533.5953960250399</Z>
                        <X_DOT units="km/s">5.7355257095613599</X_DOT>
                        <Y_DOT units="km/s">-2.3445752850697601</Y_DOT>
                        <Z_DOT units="km/s">-4.5036847097597699</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T04:51:28.908Z</EPOCH>
                        <X units="km">1761.27520400958</X>
                        <Y units="km">-6134.50272242546</Y>
                        <Z units="km">2337.0577838950599</Z>
                        <X_DOT units="km/s">5.4016052387658604</X_DOT>
                        <Y_DOT units="km/s">-0.51622467999943999</Y_DOT>
                        <Z_DOT units="km/s">-5.4064907165178102</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T04:55:28.908Z</EPOCH>
                        <X units="km">2977.8665657874899</X>
                        <Y units="km">-6033.8235064229102</Y>
                        <Z units="km">970.08282327747997</Z>
                        <X_DOT units="km/s">4.6747456994599199</X_DOT>
                        <Y_DOT units="km/s">1.35012242455763</Y_DOT>
                        <Z_DOT units="km/s">-5.9152284135033897</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T04:59:28.908Z</EPOCH>
                        <X units="km">3977.8977274362601</X>
                        <Y units="km">-5494.3353764287704</Y>
                        <Z units="km">-467.65073443812997</Z>
                        <X_DOT units="km/s">3.6080388175985001</X_DOT>
                        <Y_DOT units="km/s">3.11806851772951</Y_DOT>
                        <Z_DOT units="km/s">-5.9925294078866296</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T05:03:28.908Z</EPOCH>
                        <X units="km">4688.74446142543</X>
                        <Y units="km">-4555.4031320478098</Y>
                        <Z units="km">-1871.29899516044</Z>
                        <X_DOT units="km/s">2.2797144898567598</X_DOT>
                        <Y_DOT units="km/s">4.6584330636134004</Y_DOT>
                        <Z_DOT units="km/s">-5.6330155167180296</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T05:07:28.908Z</EPOCH>
                        <X units="km">5058.9836588226199</X>
                        <Y units="km">-3285.5278256759502</Y>
                        <Z units="km">-3138.6289110371299</Z>
                        <X_DOT units="km/s">0.78706628130555001</X_DOT>
                        <Y_DOT units="km/s">5.8591501337132996</Y_DOT>
                        <Z_DOT units="km/s">-4.8636415976395204</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T05:11:28.908Z</EPOCH>
                        <X units="km">5062.0873847393595</X>
                        <Y units="km">-1777.19532890135</Y>
                        <Z units="km">-4177.5411379049501</Z>
                        <X_DOT units="km/s">-0.76108716076877003</X_DOT>
                        <Y_DOT units="km/s">6.6336198400117103</Y_DOT>
                        <Z_DOT units="km/s">-3.74129085223877</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T05:15:28.908Z</EPOCH>
                        <X units="km">4698.2027710566199</X>
                        <Y units="km">-140.000849521313</Y>
                        <Z units="km">-4912.7298238642597</Z>
                        <X_DOT units="km/s">-2.2526351535539102</X_DOT>
                        <Y_DOT units="km/s">6.9266309412708598</Y_DOT>
                        <Z_DOT units="km/s">-2.3480950807842702</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T05:19:28.908Z</EPOCH>
                        <X units="km">3993.97595404924</X>
                        <Y units="km">1507.3452724045101</Y>
                        <Z units="km">-5291.0171989551</Z>
                        <X_DOT units="km/s">-3.5801758972925102</X_DOT>
                        <Y_DOT units="km/s">6.71780760762688</Y_DOT>
                        <Z_DOT units="km/s">-0.78516422161125998</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T05:23:28.908Z</EPOCH>
                        <X units="km">3000.5117785942498</X>
                        <Y units="km">3045.53117224374</Y>
                        <Z units="km">-5285.0381010568499</Z>
                        <X_DOT units="km/s">-4.6484156121295603</X_DOT>
                        <Y_DOT units="km/s">6.0224457309261403</Y_DOT>
                        <Z_DOT units="km/s">0.8347645752617</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T05:27:28.908Z</EPOCH>
                        <X units="km">1789.6980873448699</X>
                        <Y units="km">4363.0872318586798</Y>
                        <Z units="km">-4895.11765621002</Z>
                        <X_DOT units="km/s">-5.3804262057772902</X_DOT>
                        <Y_DOT units="km/s">4.8902306791734098</Y_DOT>
                        <Z_DOT units="km/s">2.39497765861308</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T05:31:28.908Z</EPOCH>
                        <X units="km">449.14368305187799</X>
                        <Y units="km">5364.2912238681101</Y>
                        <Z units="km">-4149.2835717071703</Z>
                        <X_DOT units="km/s">-5.7229048200404904</X_DOT>
                        <Y_DOT units="km/s">3.40200376851418</Y_DOT>
                        <Z_DOT units="km/s">3.7826483898076502</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T05:35:28.908Z</EPOCH>
                        <X units="km">-923.99429269015604</X>
                        <Y units="km">5976.06226114328</Y>
                        <Z units="km">-3101.3905332860099</Z>
                        <X_DOT units="km/s">-5.6501142661696502</X_DOT>
                        <Y_DOT units="km/s">1.6645777104125301</Y_DOT>
                        <Z_DOT units="km/s">4.8966588000318403</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T05:39:28.908Z</EPOCH>
                        <X units="km">-2229.9408465656102</X>
                        <Y units="km">6153.3808217368296</Y>
                        <Z units="km">-1827.4104003129701</Z>
                        <X_DOT units="km/s">-5.1662031222832203</X_DOT>
                        <Y_DOT units="km/s">-0.19635678913672999</Y_DOT>
                        <Z_DOT units="km/s">5.6549905241190102</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T05:43:28.908Z</EPOCH>
                        <X units="km">-3373.5517523968902</X>
                        <Y units="km">5882.79640493037</Y>
                        <Z units="km">-420.05360002345901</Z>
                        <X_DOT units="km/s">-4.3055064238631697</X_DOT>
                        <Y_DOT units="km/s">-2.0449813464528499</Y_DOT>
                        <Z_DOT units="km/s">6.0011253006079199</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T05:47:28.908Z</EPOCH>
                        <X units="km">-4271.3868004056303</X>
                        <Y units="km">5183.6561797976401</Y>
                        <Z units="km">1017.9770990318</Z>
                        <X_DOT units="km/s">-3.1306377743559</X_DOT>
                        <Y_DOT units="km/s">-3.7456317924125502</Y_DOT>
                        <Z_DOT units="km/s">5.9089481615031403</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T05:51:28.908Z</EPOCH>
                        <X units="km">-4857.9655785408804</X>
                        <Y units="km">4106.7781949952096</Y>
                        <Z units="km">2381.6154844942498</Z>
                        <X_DOT units="km/s">-1.7276774228169001</X_DOT>
                        <Y_DOT units="km/s">-5.1734031352361303</Y_DOT>
                        <Z_DOT units="km/s">5.3850218180944198</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T05:55:28.908Z</EPOCH>
                        <X units="km">-5090.6337541706898</X>
                        <Y units="km">2730.6944405171198</Y>
                        <Z units="km">3571.2656073896901</Z>
                        <X_DOT units="km/s">-0.19953635633328001</X_DOT>
                        <Y_DOT units="km/s">-6.2237303994662696</Y_DOT>
                        <Z_DOT units="km/s">4.4680458009358501</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T05:59:28.908Z</EPOCH>
                        <X units="km">-4952.67457461905</X>
                        <Y units="km">1155.78051623803</Y>
                        <Z units="km">4500.1841483115004</Z>
                        <X_DOT units="km/s">1.3419470397308599</X_DOT>
                        <Y_DOT units="km/s">-6.8202815510920098</Y_DOT>
                        <Z_DOT units="km/s">3.2256929747663099</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T06:03:28.908Z</EPOCH>
                        <X units="km">-4454.4326864224204</X>
                        <Y units="km">-503.22698515552298</Y>
                        <Z units="km">5100.8192671325796</Z>
                        <X_DOT units="km/s">2.78452807144695</X_DOT>
                        <Y_DOT units="km/s">-6.9203773302758602</Y_DOT>
                        <Z_DOT units="km/s">1.7491564151340699</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T06:07:28.908Z</EPOCH>
                        <X units="km">-3632.4069675065798</X>
                        <Y units="km">-2125.6671321914801</Y>
                        <Z units="km">5329.6358625396697</Z>
                        <X_DOT units="km/s">4.0237885985510902</X_DOT>
                        <Y_DOT units="km/s">-6.5175168345322803</Y_DOT>
                        <Z_DOT units="km/s">0.14612123356462001</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T06:11:28.908Z</EPOCH>
                        <X units="km">-2546.4882594339601</X>
                        <Y units="km">-3593.67770346006</Y>
                        <Z units="km">5170.1471804443099</Z>
                        <X_DOT units="km/s">4.9703287139620898</X_DOT>
                        <Y_DOT units="km/s">-5.6413245217110797</Y_DOT>
                        <Z_DOT units="km/s">-1.46702511395047</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T06:15:28.908Z</EPOCH>
                        <X units="km">-1275.60136489501</X>
                        <Y units="km">-4800.6356376535696</Y>
                        <Z units="km">4634.02971553111</Z>
                        <X_DOT units="km/s">5.5558335252145703</X_DOT>
                        <Y_DOT units="km/s">-4.3552805944710196</Y_DOT>
                        <Z_DOT units="km/s">-2.9733527148797498</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T06:19:28.908Z</EPOCH>
                        <X units="km">87.951894906746503</X>
                        <Y units="km">-5658.7971291024496</Y>
                        <Z units="km">3760.2710660037101</Z>
                        <X_DOT units="km/s">5.7378092420370601</X_DOT>
                        <Y_DOT units="km/s">-2.7523220429749999</Y_DOT>
                        <Z_DOT units="km/s">-4.2635235830830496</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T06:23:28.908Z</EPOCH>
                        <X units="km">1445.10248921897</X>
                        <Y units="km">-6105.6445518883502</Y>
                        <Z units="km">2612.42381721534</Z>
                        <X_DOT units="km/s">5.5027490841639901</X_DOT>
                        <Y_DOT units="km/s">-0.94856852146186998</Y_DOT>
                        <Z_DOT units="km/s">-5.2433847759947803</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T06:27:28.908Z</EPOCH>
                        <X units="km">2697.1778247144898</X>
                        <Y units="km">-6108.5361936223999</Y>
                        <Z units="km">1274.08690419446</Z>
                        <X_DOT units="km/s">4.8675039237046303</X_DOT>
                        <Y_DOT units="km/s">0.92467317718330999</Y_DOT>
                        <Z_DOT units="km/s">-5.8411686967461902</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T06:31:28.908Z</EPOCH>
                        <X units="km">3753.1187623136002</X>
                        <Y units="km">-5667.19355970174</Y>
                        <Z units="km">-157.17567647640601</Z>
                        <X_DOT units="km/s">3.8783199462648099</X_DOT>
                        <Y_DOT units="km/s">2.73067038624243</Y_DOT>
                        <Z_DOT units="km/s">-6.0129895894624603</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T06:35:28.908Z</EPOCH>
                        <X units="km">4536.1983636999503</X>
                        <Y units="km">-4813.79853366933</Y>
                        <Z units="km">-1576.98502683621</Z>
                        <X_DOT units="km/s">2.60767391525799</X_DOT>
                        <Y_DOT units="km/s">4.3373735119129497</Y_DOT>
                        <Z_DOT units="km/s">-5.74638079666998</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T06:39:28.908Z</EPOCH>
                        <X units="km">4989.7013851468801</X>
                        <Y units="km">-3610.6262320645901</Y>
                        <Z units="km">-2881.8929856944101</Z>
                        <X_DOT units="km/s">1.1487209257938999</X_DOT>
                        <Y_DOT units="km/s">5.62771994181435</Y_DOT>
                        <Z_DOT units="km/s">-5.0614796582046999</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T06:43:28.908Z</EPOCH>
                        <X units="km">5081.0247121551602</X>
                        <Y units="km">-2145.3440698146401</Y>
                        <Z units="km">-3977.02186158721</Z>
                        <X_DOT units="km/s">-0.39205709862506999</X_DOT>
                        <Y_DOT units="km/s">6.5084450642970504</Y_DOT>
                        <Z_DOT units="km/s">-4.0090436826543101</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T06:47:28.908Z</EPOCH>
                        <X units="km">4803.9150321848401</X>
                        <Y units="km">-524.47364958317803</Y>
                        <Z units="km">-4782.9497135810598</Z>
                        <X_DOT units="km/s">-1.9029185660118</X_DOT>
                        <Y_DOT units="km/s">6.91656635723887</Y_DOT>
                        <Z_DOT units="km/s">-2.6662428861796799</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T06:51:28.908Z</EPOCH>
                        <X units="km">4178.7587166702097</X>
                        <Y units="km">1134.4112063580901</Y>
                        <Z units="km">-5241.3599844137998</Z>
                        <X_DOT units="km/s">-3.27493848859792</X_DOT>
                        <Y_DOT units="km/s">6.8234263868851102</Y_DOT>
                        <Z_DOT units="km/s">-1.13066016928869</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T06:55:28.908Z</EPOCH>
                        <X units="km">3250.9813730791898</X>
                        <Y units="km">2711.14550983254</Y>
                        <Z units="km">-5319.10190672719</Z>
                        <X_DOT units="km/s">-4.4095719752650302</X_DOT>
                        <Y_DOT units="km/s">6.2361358754208904</Y_DOT>
                        <Z_DOT units="km/s">0.48680015318518999</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T06:59:28.908Z</EPOCH>
                        <X units="km">2087.7411880988702</X>
                        <Y units="km">4091.5008139086099</Y>
                        <Z units="km">-5010.4730056468297</Z>
                        <X_DOT units="km/s">-5.2252441540709702</X_DOT>
                        <Y_DOT units="km/s">5.19673166692092</Y_DOT>
                        <Z_DOT units="km/s">2.0696178483265002</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T07:03:28.908Z</EPOCH>
                        <X units="km">773.18783116468705</X>
                        <Y units="km">5175.2679759070197</Y>
                        <Z units="km">-4337.6294376667502</Z>
                        <X_DOT units="km/s">-5.6627643124048301</X_DOT>
                        <Y_DOT units="km/s">3.7793884117793501</Y_DOT>
                        <Z_DOT units="km/s">3.50346929159653</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T07:07:28.908Z</EPOCH>
                        <X units="km">-597.45395116488305</X>
                        <Y units="km">5883.4430274657298</Y>
                        <Z units="km">-3349.1141688944499</Z>
                        <X_DOT units="km/s">-5.6896267039923503</X_DOT>
                        <Y_DOT units="km/s">2.08568896244382</Y_DOT>
                        <Z_DOT units="km/s">4.6840793273027899</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T07:11:28.908Z</EPOCH>
                        <X units="km">-1924.6534439608199</X>
                        <Y units="km">6164.0418005031897</Y>
                        <Z units="km">-2116.5333957610801</Z>
                        <X_DOT units="km/s">-5.3027641969961703</X_DOT>
                        <Y_DOT units="km/s">0.23794518767945999</Y_DOT>
                        <Z_DOT units="km/s">5.5247275279216597</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T07:15:28.908Z</EPOCH>
                        <X units="km">-3111.78257578277</X>
                        <Y units="km">5996.0935333245598</Y>
                        <Z units="km">-729.51692571605304</Z>
                        <X_DOT units="km/s">-4.5293936640621997</X_DOT>
                        <Y_DOT units="km/s">-1.6292628955187101</Y_DOT>
                        <Z_DOT units="km/s">5.9629695844442097</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T07:19:28.908Z</EPOCH>
                        <X units="km">-4072.25177506617</X>
                        <Y units="km">5391.4064828841902</Y>
                        <Z units="km">710.77573336405806</Z>
                        <X_DOT units="km/s">-3.4254739093039301</X_DOT>
                        <Y_DOT units="km/s">-3.37910336855593</Y_DOT>
                        <Z_DOT units="km/s">5.9658423481868503</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T07:23:28.908Z</EPOCH>
                        <X units="km">-4735.98043414731</X>
                        <Y units="km">4393.8590070172304</Y>
                        <Z units="km">2099.1210158505701</Z>
                        <X_DOT units="km/s">-2.0718124800958502</X_DOT>
                        <Y_DOT units="km/s">-4.8828898257918398</Y_DOT>
                        <Z_DOT units="km/s">5.5327445740764896</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T07:27:28.908Z</EPOCH>
                        <X units="km">-5054.6683282564099</X>
                        <Y units="km">3076.1907557730501</Y>
                        <Z units="km">3334.1010709481302</Z>
                        <X_DOT units="km/s">-0.56783774676846999</X_DOT>
                        <Y_DOT units="km/s">-6.0304312058365097</Y_DOT>
                        <Z_DOT units="km/s">4.6957418085498004</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T07:31:28.908Z</EPOCH>
                        <X units="km">-5005.3175671201798</X>
                        <Y units="km">1534.51613851702</Y>
                        <Z units="km">4325.6405461470004</Z>
                        <X_DOT units="km/s">0.97636937730716</X_DOT>
                        <Y_DOT units="km/s">-6.7382667765811899</Y_DOT>
                        <Z_DOT units="km/s">3.51661841038027</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T07:35:28.908Z</EPOCH>
                        <X units="km">-4591.8083085501203</X>
                        <Y units="km">-118.829961833045</Y>
                        <Z units="km">5001.5881556493796</Z>
                        <X_DOT units="km/s">2.44830539700988</X_DOT>
                        <Y_DOT units="km/s">-6.9554667555781799</Y_DOT>
                        <Z_DOT units="km/s">2.0819826793802498</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T07:39:28.908Z</EPOCH>
                        <X units="km">-3844.4856481788001</X>
                        <Y units="km">-1763.5551451251399</Y>
                        <Z units="km">5312.9070816045396</Z>
                        <X_DOT units="km/s">3.7412616364166502</X_DOT>
                        <Y_DOT units="km/s">-6.6669870604586903</Y_DOT>
                        <Z_DOT units="km/s">0.49662674685181002</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T07:43:28.908Z</EPOCH>
                        <X units="km">-2817.8413085908201</X>
                        <Y units="km">-3280.1542308512899</Y>
                        <Z units="km">5237.1183437135396</Z>
                        <X_DOT units="km/s">4.7618985099976996</X_DOT>
                        <Y_DOT units="km/s">-5.8942963438113596</Y_DOT>
                        <Z_DOT units="km/s">-1.12428527837267</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T07:47:28.908Z</EPOCH>
                        <X units="km">-1586.5169792655499</X>
                        <Y units="km">-4558.4806533942301</Y>
                        <Z units="km">4779.8197576131297</Z>
                        <X_DOT units="km/s">5.4365825415653299</X_DOT>
                        <Y_DOT units="km/s">-4.6934315287139201</Y_DOT>
                        <Z_DOT units="km/s">-2.6632732855401602</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T07:51:28.908Z</EPOCH>
                        <X units="km">-239.94712051093001</X>
                        <Y units="km">-5505.6226082774001</Y>
                        <Z units="km">3974.2729149689098</Z>
                        <X_DOT units="km/s">5.7164050556080799</X_DOT>
                        <Y_DOT units="km/s">-3.1511707266938598</Y_DOT>
                        <Z_DOT units="km/s">-4.0086422621631304</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T07:55:28.908Z</EPOCH>
                        <X units="km">1124.04329658694</X>
                        <Y units="km">-6052.6157983056501</Y>
                        <Z units="km">2879.0609783871801</Z>
                        <X_DOT units="km/s">5.5808099233580197</X_DOT>
                        <Y_DOT units="km/s">-1.3791617531520901</Y_DOT>
                        <Z_DOT units="km/s">-5.0623365000289704</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T07:59:28.908Z</EPOCH>
                        <X units="km">2406.2939344614401</X>
                        <Y units="km">-6159.5301428811399</Y>
                        <Z units="km">1573.9319549970501</Z>
                        <X_DOT units="km/s">5.0393712673832098</X_DOT>
                        <Y_DOT units="km/s">0.49370924748273998</Y_DOT>
                        <Z_DOT units="km/s">-5.7471791970106203</Z_DOT>
                    </stateVector>
                </data>
            </segment>
        </body>
    </oem>
</ndm>
