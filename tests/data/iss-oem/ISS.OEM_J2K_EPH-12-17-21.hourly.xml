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
                        <EPOCH>2021-351T12:00:00.000Z</EPOCH>
                        <X units="km">6440.6730088894001</X>
                        <Y units="km">-1789.16058162535</Y>
                        <Z units="km">-1256.6310900307999</Z>
                        <X_DOT units="km/s">0.23702244500986</X_DOT>
                        <Y_DOT units="km/s">4.9447375731792196</Y_DOT>
                        <Z_DOT units="km/s">-5.8406582481715796</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T13:00:00.000Z</EPOCH>
                        <X units="km">-4094.72039058581</X>
                        <Y units="km">-2377.0465543983501</Y>
                        <Z units="km">4870.1431675323602</Z>
                        <X_DOT units="km/s">5.5925880283284197</X_DOT>
                        <Y_DOT units="km/s">-4.6345559386941204</Y_DOT>
                        <Z_DOT units="km/s">2.4382988916185901</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T14:00:00.000Z</EPOCH>
                        <X units="km">-1416.0875982693301</X>
                        <Y units="km">4717.2963207478697</Y>
                        <Z units="km">-4687.8835265895896</Z>
                        <X_DOT units="km/s">-7.0590626805322598</X_DOT>
                        <Y_DOT units="km/s">0.72715023320584005</Y_DOT>
                        <Z_DOT units="km/s">2.86759991842567</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T15:00:00.000Z</EPOCH>
                        <X units="km">5833.0383195680997</X>
                        <Y units="km">-3397.0396303317798</Y>
                        <Z units="km">822.04924923528097</Z>
                        <X_DOT units="km/s">3.0356305448505601</X_DOT>
                        <Y_DOT units="km/s">3.7642505251376299</Y_DOT>
                        <Z_DOT units="km/s">-5.93867281028328</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T16:00:00.000Z</EPOCH>
                        <X units="km">-5688.1675586484198</X>
                        <Y units="km">-559.76428077637001</Y>
                        <Z units="km">3671.44028534465</Z>
                        <X_DOT units="km/s">3.34319162854068</X_DOT>
                        <Y_DOT units="km/s">-5.3438197681416399</Y_DOT>
                        <Z_DOT units="km/s">4.3576317869877101</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T17:00:00.000Z</EPOCH>
                        <X units="km">1132.8660470212401</X>
                        <Y units="km">4100.5741358708801</Y>
                        <Z units="km">-5305.3271952794003</Z>
                        <X_DOT units="km/s">-7.1022304264382496</X_DOT>
                        <Y_DOT units="km/s">2.7759122881735099</Y_DOT>
                        <Z_DOT units="km/s">0.63222399916702998</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T18:00:00.000Z</EPOCH>
                        <X units="km">4310.3072719573702</X>
                        <Y units="km">-4464.5017248362901</Y>
                        <Z units="km">2774.96528100757</Z>
                        <X_DOT units="km/s">5.3398810346930796</X_DOT>
                        <Y_DOT units="km/s">1.95528174416038</Y_DOT>
                        <Z_DOT units="km/s">-5.1308817310921402</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T19:00:00.000Z</EPOCH>
                        <X units="km">-6375.0344720363601</X>
                        <Y units="km">1367.20780131785</Y>
                        <Z units="km">1912.4436527945099</Z>
                        <X_DOT units="km/s">0.57711845676298001</X_DOT>
                        <Y_DOT units="km/s">-5.1854291027866504</Y_DOT>
                        <Z_DOT units="km/s">5.6135859329081201</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T20:00:00.000Z</EPOCH>
                        <X units="km">3490.0988141601201</X>
                        <Y units="km">2809.06939816356</Y>
                        <Z units="km">-5117.4052451839998</Z>
                        <X_DOT units="km/s">-6.0299722550341901</X_DOT>
                        <Y_DOT units="km/s">4.3921969341196201</Y_DOT>
                        <Z_DOT units="km/s">-1.6982306999117001</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T21:00:00.000Z</EPOCH>
                        <X units="km">2117.23963284212</X>
                        <Y units="km">-4812.6898316911402</Y>
                        <Z units="km">4304.7218760340502</Z>
                        <X_DOT units="km/s">6.7888732681285804</X_DOT>
                        <Y_DOT units="km/s">-0.19136559189626001</Y_DOT>
                        <Z_DOT units="km/s">-3.5417009508500201</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T22:00:00.000Z</EPOCH>
                        <X units="km">-6051.2211284380601</X>
                        <Y units="km">3090.6175245301001</Y>
                        <Z units="km">-139.04779049132</Z>
                        <X_DOT units="km/s">-2.2653829156249299</X_DOT>
                        <Y_DOT units="km/s">-4.1752589143967302</Y_DOT>
                        <Z_DOT units="km/s">6.0128907145870203</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-351T23:00:00.000Z</EPOCH>
                        <X units="km">5284.8637520707598</X>
                        <Y units="km">1046.9875448682701</Y>
                        <Z units="km">-4152.6949498795602</Z>
                        <X_DOT units="km/s">-4.0169665155340901</X_DOT>
                        <Y_DOT units="km/s">5.3099958301073498</Y_DOT>
                        <Z_DOT units="km/s">-3.7711874070806402</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T00:00:00.000Z</EPOCH>
                        <X units="km">-396.94129384371098</X>
                        <Y units="km">-4378.1561352993704</Y>
                        <Z units="km">5179.0067368106502</Z>
                        <X_DOT units="km/s">7.1592017347586703</X_DOT>
                        <Y_DOT units="km/s">-2.3286122309118098</Y_DOT>
                        <Z_DOT units="km/s">-1.4134402804383499</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T01:00:00.000Z</EPOCH>
                        <X units="km">-4773.2751474223696</X>
                        <Y units="km">4326.2478939612902</Y>
                        <Z units="km">-2169.7192489756699</Z>
                        <X_DOT units="km/s">-4.7317319583248301</X_DOT>
                        <Y_DOT units="km/s">-2.4715060373034898</Y_DOT>
                        <Z_DOT units="km/s">5.4936666381559203</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T02:00:00.000Z</EPOCH>
                        <X units="km">6238.4591191094796</X>
                        <Y units="km">-905.41914347169802</Y>
                        <Z units="km">-2556.1913485190498</Z>
                        <X_DOT units="km/s">-1.3805299812665499</X_DOT>
                        <Y_DOT units="km/s">5.3725890783850199</Y_DOT>
                        <Z_DOT units="km/s">-5.2744456082725497</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T03:00:00.000Z</EPOCH>
                        <X units="km">-2833.3359852998701</X>
                        <Y units="km">-3223.37348041105</Y>
                        <Z units="km">5264.5052835798497</Z>
                        <X_DOT units="km/s">6.3989852947438104</X_DOT>
                        <Y_DOT units="km/s">-4.1081282536712198</Y_DOT>
                        <Z_DOT units="km/s">0.93046383871547</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T04:00:00.000Z</EPOCH>
                        <X units="km">-2749.8589071339302</X>
                        <Y units="km">4867.0774040096103</Y>
                        <Z units="km">-3869.4846343527001</Z>
                        <X_DOT units="km/s">-6.4323984017052096</X_DOT>
                        <Y_DOT units="km/s">-0.34861690866032002</Y_DOT>
                        <Z_DOT units="km/s">4.1381857982003902</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T05:00:00.000Z</EPOCH>
                        <X units="km">6203.5408969709397</X>
                        <Y units="km">-2729.6677879142098</Y>
                        <Z units="km">-571.18859178988805</Z>
                        <X_DOT units="km/s">1.45990351180816</X_DOT>
                        <Y_DOT units="km/s">4.5586253557595597</Y_DOT>
                        <Z_DOT units="km/s">-5.9761872988544003</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T06:00:00.000Z</EPOCH>
                        <X units="km">-4807.2707399299898</X>
                        <Y units="km">-1530.3898478246899</Y>
                        <Z units="km">4547.7417618098698</Z>
                        <X_DOT units="km/s">4.63431982124479</X_DOT>
                        <Y_DOT units="km/s">-5.2361634431923596</Y_DOT>
                        <Z_DOT units="km/s">3.1337961323695498</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T07:00:00.000Z</EPOCH>
                        <X units="km">-306.97968640286598</X>
                        <Y units="km">4619.8292816920502</Y>
                        <Z units="km">-4979.8068255999497</Z>
                        <X_DOT units="km/s">-7.1065477405381801</X_DOT>
                        <Y_DOT units="km/s">1.84819951066808</Y_DOT>
                        <Z_DOT units="km/s">2.1566945905957899</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T08:00:00.000Z</EPOCH>
                        <X units="km">5191.3592742010296</X>
                        <Y units="km">-4127.4484865412196</Y>
                        <Z units="km">1500.36270697542</Z>
                        <X_DOT units="km/s">4.0540456392404103</X_DOT>
                        <Y_DOT units="km/s">2.9916723682313</Y_DOT>
                        <Z_DOT units="km/s">-5.7675794629910797</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T09:00:00.000Z</EPOCH>
                        <X units="km">-6009.9502657472303</X>
                        <Y units="km">429.686813764362</Y>
                        <Z units="km">3137.732523486</Z>
                        <X_DOT units="km/s">2.1476146073018398</X_DOT>
                        <Y_DOT units="km/s">-5.52208551358666</Y_DOT>
                        <Z_DOT units="km/s">4.86091123530072</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T10:00:00.000Z</EPOCH>
                        <X units="km">2169.0997164079099</X>
                        <Y units="km">3619.1201888496998</Y>
                        <Z units="km">-5333.6809250645902</Z>
                        <X_DOT units="km/s">-6.6587386722174502</X_DOT>
                        <Y_DOT units="km/s">3.7651656999526102</Y_DOT>
                        <Z_DOT units="km/s">-0.14948199777661</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T11:00:00.000Z</EPOCH>
                        <X units="km">3366.2274568912799</X>
                        <Y units="km">-4867.3148904439704</Y>
                        <Z units="km">3343.4531377400199</Z>
                        <X_DOT units="km/s">5.9930540245893003</X_DOT>
                        <Y_DOT units="km/s">0.91953897208639002</Y_DOT>
                        <Z_DOT units="km/s">-4.6798850090903503</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T12:00:00.000Z</EPOCH>
                        <X units="km">-6255.5350267375597</X>
                        <Y units="km">2342.3596074616198</Y>
                        <Z units="km">1247.40178371513</Z>
                        <X_DOT units="km/s">-0.66626932186475996</X_DOT>
                        <Y_DOT units="km/s">-4.9083259175648601</Y_DOT>
                        <Z_DOT units="km/s">5.8478081894260798</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T13:00:00.000Z</EPOCH>
                        <X units="km">4288.2926194463898</X>
                        <Y units="km">2019.0287050826801</Y>
                        <Z units="km">-4878.3335367721902</Z>
                        <X_DOT units="km/s">-5.1676938976351696</X_DOT>
                        <Y_DOT units="km/s">5.0906341899005403</Y_DOT>
                        <Z_DOT units="km/s">-2.4328130181013798</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T14:00:00.000Z</EPOCH>
                        <X units="km">1021.74236234248</X>
                        <Y units="km">-4820.7881010065503</Y>
                        <Z units="km">4677.5961330764803</Z>
                        <X_DOT units="km/s">6.9733281299290999</X_DOT>
                        <Y_DOT units="km/s">-1.3248643098673301</Y_DOT>
                        <Z_DOT units="km/s">-2.8792520559764099</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T15:00:00.000Z</EPOCH>
                        <X units="km">-5510.1418476764502</X>
                        <Y units="km">3891.3649403353402</Y>
                        <Z units="km">-832.54096321192105</Z>
                        <X_DOT units="km/s">-3.3542299382008798</X_DOT>
                        <Y_DOT units="km/s">-3.4861953043930001</Y_DOT>
                        <Z_DOT units="km/s">5.9415456566478202</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T16:00:00.000Z</EPOCH>
                        <X units="km">5718.7982801664002</X>
                        <Y units="km">74.460726477031898</Y>
                        <Z units="km">-3682.3500231828298</Z>
                        <X_DOT units="km/s">-2.8735231744994101</X_DOT>
                        <Y_DOT units="km/s">5.6039214956342596</Y_DOT>
                        <Z_DOT units="km/s">-4.3482396419591103</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T17:00:00.000Z</EPOCH>
                        <X units="km">-1466.4402747664201</X>
                        <Y units="km">-3989.03520538157</Y>
                        <Z units="km">5298.77928506444</Z>
                        <X_DOT units="km/s">6.8466035070515501</X_DOT>
                        <Y_DOT units="km/s">-3.3751555909981898</Y_DOT>
                        <Z_DOT units="km/s">-0.64139982832203002</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T18:00:00.000Z</EPOCH>
                        <X units="km">-3899.4344170314998</X>
                        <Y units="km">4821.9225283596797</Y>
                        <Z units="km">-2785.2466886504099</Z>
                        <X_DOT units="km/s">-5.4912841518317403</X_DOT>
                        <Y_DOT units="km/s">-1.48303345230324</Y_DOT>
                        <Z_DOT units="km/s">5.1289179575480199</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T19:00:00.000Z</EPOCH>
                        <X units="km">6240.0087118372603</X>
                        <Y units="km">-1902.76154814651</Y>
                        <Z units="km">-1926.6139362374499</Z>
                        <X_DOT units="km/s">-0.13887757426339001</X_DOT>
                        <Y_DOT units="km/s">5.2124402679983</Y_DOT>
                        <Z_DOT units="km/s">-5.6048573578484602</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T20:00:00.000Z</EPOCH>
                        <X units="km">-3706.7197918597699</X>
                        <Y units="km">-2499.5865400562702</Y>
                        <Z units="km">5112.8070365436397</Z>
                        <X_DOT units="km/s">5.6414456165314997</X_DOT>
                        <Y_DOT units="km/s">-4.8992311120087102</Y_DOT>
                        <Z_DOT units="km/s">1.69501329758587</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T21:00:00.000Z</EPOCH>
                        <X units="km">-1683.9913487423801</X>
                        <Y units="km">4978.0963605290199</Y>
                        <Z units="km">-4314.2598475285504</Z>
                        <X_DOT units="km/s">-6.7441204595421196</X_DOT>
                        <Y_DOT units="km/s">0.77946464254041004</Y_DOT>
                        <Z_DOT units="km/s">3.5368201188685302</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T22:00:00.000Z</EPOCH>
                        <X units="km">5774.0717582053903</X>
                        <Y units="km">-3591.5752819809099</Y>
                        <Z units="km">121.824291392414</Z>
                        <X_DOT units="km/s">2.6017054562853401</X_DOT>
                        <Y_DOT units="km/s">3.9689778998214198</Y_DOT>
                        <Z_DOT units="km/s">-6.0095831978301897</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-352T23:00:00.000Z</EPOCH>
                        <X units="km">-5346.57966791739</X>
                        <Y units="km">-587.52075229106504</Y>
                        <Z units="km">4147.8442890363203</Z>
                        <X_DOT units="km/s">3.5526248104284202</X_DOT>
                        <Y_DOT units="km/s">-5.6437809567273902</Y_DOT>
                        <Z_DOT units="km/s">3.77511033636228</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-353T00:00:00.000Z</EPOCH>
                        <X units="km">781.65767426043203</X>
                        <Y units="km">4327.8694653196399</Y>
                        <Z units="km">-5186.8600414514003</Z>
                        <X_DOT units="km/s">-6.9242720796870501</X_DOT>
                        <Y_DOT units="km/s">2.9356296416352698</Y_DOT>
                        <Z_DOT units="km/s">1.4100062999051599</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-353T01:00:00.000Z</EPOCH>
                        <X units="km">4399.4997850486398</X>
                        <Y units="km">-4715.4507989090298</Y>
                        <Z units="km">2152.8730093561899</Z>
                        <X_DOT units="km/s">4.9151538151070202</X_DOT>
                        <Y_DOT units="km/s">2.0647814968726799</Y_DOT>
                        <Z_DOT units="km/s">-5.4985075805802204</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-353T02:00:00.000Z</EPOCH>
                        <X units="km">-6129.7853068941904</X>
                        <Y units="km">1441.58099355116</Y>
                        <Z units="km">2549.7400096102801</Z>
                        <X_DOT units="km/s">0.91404733409260996</X_DOT>
                        <Y_DOT units="km/s">-5.4778573178319796</Y_DOT>
                        <Z_DOT units="km/s">5.28189441613209</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-353T03:00:00.000Z</EPOCH>
                        <X units="km">3106.7055412240902</X>
                        <Y units="km">2968.7485686187201</Y>
                        <Z units="km">-5271.9448799009897</Z>
                        <X_DOT units="km/s">-6.0136232712948496</X_DOT>
                        <Y_DOT units="km/s">4.6373450805161998</Y_DOT>
                        <Z_DOT units="km/s">-0.92852176727071001</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-353T04:00:00.000Z</EPOCH>
                        <X units="km">2340.4103136418698</X>
                        <Y units="km">-5084.0922953522904</Y>
                        <Z units="km">3855.3015666239198</Z>
                        <X_DOT units="km/s">6.4348955416685998</X_DOT>
                        <Y_DOT units="km/s">-0.19501400767901</Y_DOT>
                        <Z_DOT units="km/s">-4.1496805963004899</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-353T05:00:00.000Z</EPOCH>
                        <X units="km">-5937.2027070344302</X>
                        <Y units="km">3257.3254248333801</Y>
                        <Z units="km">562.29749973369098</Z>
                        <X_DOT units="km/s">-1.85126792824633</X_DOT>
                        <Y_DOT units="km/s">-4.4175796359994202</Y_DOT>
                        <Z_DOT units="km/s">5.9826501762803304</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-353T06:00:00.000Z</EPOCH>
                        <X units="km">4925.4357859309603</X>
                        <Y units="km">1115.2549245099301</Y>
                        <Z units="km">-4556.9868181494103</Z>
                        <X_DOT units="km/s">-4.1642708410765801</X_DOT>
                        <Y_DOT units="km/s">5.6062933812983697</Y_DOT>
                        <Z_DOT units="km/s">-3.12571167591509</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-353T07:00:00.000Z</EPOCH>
                        <X units="km">-72.371625182175293</X>
                        <Y units="km">-4631.2735977144603</Y>
                        <Z units="km">4970.0298230318604</Z>
                        <X_DOT units="km/s">6.9269003876482804</X_DOT>
                        <Y_DOT units="km/s">-2.4457766449582099</Y_DOT>
                        <Z_DOT units="km/s">-2.1697922693526701</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-353T08:00:00.000Z</EPOCH>
                        <X units="km">-4806.77254055714</X>
                        <Y units="km">4562.0589067462397</Y>
                        <Z units="km">-1510.24103189425</Z>
                        <X_DOT units="km/s">-4.3014521961117298</X_DOT>
                        <Y_DOT units="km/s">-2.6285762522977301</Y_DOT>
                        <Z_DOT units="km/s">5.7695590001466597</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-353T09:00:00.000Z</EPOCH>
                        <X units="km">5955.7731479854601</X>
                        <Y units="km">-938.19787131528403</Y>
                        <Z units="km">-3150.2705449928799</Z>
                        <X_DOT units="km/s">-1.67080642147583</X_DOT>
                        <Y_DOT units="km/s">5.6796717522606404</Y_DOT>
                        <Z_DOT units="km/s">-4.8501166989371498</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-353T10:00:00.000Z</EPOCH>
                        <X units="km">-2456.5926541173599</X>
                        <Y units="km">-3422.4762623788001</Y>
                        <Z units="km">5327.8867648533496</Z>
                        <X_DOT units="km/s">6.3218744439003398</X_DOT>
                        <Y_DOT units="km/s">-4.3244322285216699</Y_DOT>
                        <Z_DOT units="km/s">0.14053577071744999</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-353T11:00:00.000Z</EPOCH>
                        <X units="km">-2923.6534514802602</X>
                        <Y units="km">5140.7301653574395</Y>
                        <Z units="km">-3353.5853077572801</Z>
                        <X_DOT units="km/s">-6.0506427963704796</X_DOT>
                        <Y_DOT units="km/s">-0.39489364313738001</Y_DOT>
                        <Z_DOT units="km/s">4.6766586127527203</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-353T12:00:00.000Z</EPOCH>
                        <X units="km">6039.2145912167798</X>
                        <Y units="km">-2862.7490007664801</Y>
                        <Z units="km">-1264.23942936801</Z>
                        <X_DOT units="km/s">1.0721721472982</X_DOT>
                        <Y_DOT units="km/s">4.8333007332889304</Y_DOT>
                        <Z_DOT units="km/s">-5.8399823897820999</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-353T13:00:00.000Z</EPOCH>
                        <X units="km">-4435.0887090722899</X>
                        <Y units="km">-1644.0936404740401</Y>
                        <Z units="km">4874.04212197379</Z>
                        <X_DOT units="km/s">4.7214812100635397</X_DOT>
                        <Y_DOT units="km/s">-5.5229826418046404</Y_DOT>
                        <Z_DOT units="km/s">2.43162995427878</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-353T14:00:00.000Z</EPOCH>
                        <X units="km">-593.77576497269001</X>
                        <Y units="km">4891.35427818268</Y>
                        <Z units="km">-4685.9713693336698</Z>
                        <X_DOT units="km/s">-6.8279061848864604</X_DOT>
                        <Y_DOT units="km/s">1.9216225678772101</Y_DOT>
                        <Z_DOT units="km/s">2.8751929039923501</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-353T15:00:00.000Z</EPOCH>
                        <X units="km">5168.5422718893196</X>
                        <Y units="km">-4343.4699107248098</Y>
                        <Z units="km">814.246949856367</Z>
                        <X_DOT units="km/s">3.62703209259467</X_DOT>
                        <Y_DOT units="km/s">3.19282305076471</Y_DOT>
                        <Z_DOT units="km/s">-5.9413607137014699</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-353T16:00:00.000Z</EPOCH>
                        <X units="km">-5695.7355568576404</X>
                        <Y units="km">418.385513384045</Y>
                        <Z units="km">3677.6769887058299</Z>
                        <X_DOT units="km/s">2.3865203428149</X_DOT>
                        <Y_DOT units="km/s">-5.8383227629596197</Y_DOT>
                        <Z_DOT units="km/s">4.3529984329852898</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-353T17:00:00.000Z</EPOCH>
                        <X units="km">1811.26440577722</X>
                        <Y units="km">3848.8397279720298</Y>
                        <Z units="km">-5306.0726660144201</Z>
                        <X_DOT units="km/s">-6.5227763279759703</X_DOT>
                        <Y_DOT units="km/s">3.9477715911254601</Y_DOT>
                        <Z_DOT units="km/s">0.64071237471621001</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-353T18:00:00.000Z</EPOCH>
                        <X units="km">3488.47166497236</X>
                        <Y units="km">-5136.0132407435003</Y>
                        <Z units="km">2768.3183102580701</Z>
                        <X_DOT units="km/s">5.5892361921487304</X_DOT>
                        <Y_DOT units="km/s">1.01724825477995</Y_DOT>
                        <Z_DOT units="km/s">-5.1368915950034504</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-353T19:00:00.000Z</EPOCH>
                        <X units="km">-6045.3720153885297</X>
                        <Y units="km">2435.1318544343499</Y>
                        <Z units="km">1919.6657627673401</Z>
                        <X_DOT units="km/s">-0.31084759458123001</X_DOT>
                        <Y_DOT units="km/s">-5.2104090716134301</Y_DOT>
                        <Z_DOT units="km/s">5.6122164896266904</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-353T20:00:00.000Z</EPOCH>
                        <X units="km">3912.9300751578398</X>
                        <Y units="km">2174.1211260589598</Y>
                        <Z units="km">-5121.2160561855999</Z>
                        <X_DOT units="km/s">-5.1931354379461103</X_DOT>
                        <Y_DOT units="km/s">5.3576598306659697</Y_DOT>
                        <Z_DOT units="km/s">-1.6899001321263001</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-353T21:00:00.000Z</EPOCH>
                        <X units="km">1270.33928460074</X>
                        <Y units="km">-5105.5138808489401</Y>
                        <Z units="km">4300.3494003655596</Z>
                        <X_DOT units="km/s">6.6524804214535296</X_DOT>
                        <Y_DOT units="km/s">-1.3455021891811401</Y_DOT>
                        <Z_DOT units="km/s">-3.5504913868974</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-353T22:00:00.000Z</EPOCH>
                        <X units="km">-5434.5455050103701</X>
                        <Y units="km">4078.4075886149599</Y>
                        <Z units="km">-131.24678653692001</Z>
                        <X_DOT units="km/s">-2.9382409694170302</X_DOT>
                        <Y_DOT units="km/s">-3.73016655527204</Y_DOT>
                        <Z_DOT units="km/s">6.0146443130699101</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-353T23:00:00.000Z</EPOCH>
                        <X units="km">5381.5846313723196</X>
                        <Y units="km">131.30411917420801</Y>
                        <Z units="km">-4159.0195943156104</Z>
                        <X_DOT units="km/s">-3.0555781391999601</X_DOT>
                        <Y_DOT units="km/s">5.9192635218217902</Y_DOT>
                        <Z_DOT units="km/s">-3.76466329433083</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-354T00:02:30.000Z</EPOCH>
                        <X units="km">-122.136123377956</X>
                        <Y units="km">-4713.1596370689904</Y>
                        <Z units="km">4891.6006588440096</Z>
                        <X_DOT units="km/s">6.7747990803127998</X_DOT>
                        <Y_DOT units="km/s">-2.6613234409550901</Y_DOT>
                        <Z_DOT units="km/s">-2.3860312583991901</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-354T01:02:30.000Z</EPOCH>
                        <X units="km">-4668.3083066101799</X>
                        <Y units="km">4762.8428039791597</Y>
                        <Z units="km">-1311.1337584266701</Z>
                        <X_DOT units="km/s">-4.2532059261653297</X_DOT>
                        <Y_DOT units="km/s">-2.5700446387629801</Y_DOT>
                        <Z_DOT units="km/s">5.83166110922883</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-354T02:02:30.000Z</EPOCH>
                        <X units="km">5837.3294096720001</X>
                        <Y units="km">-1101.6318351693701</Y>
                        <Z units="km">-3315.1344735554499</Z>
                        <X_DOT units="km/s">-1.5758325606168599</X_DOT>
                        <Y_DOT units="km/s">5.8228571708270502</Y_DOT>
                        <Z_DOT units="km/s">-4.7093134261329199</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-354T03:02:30.000Z</EPOCH>
                        <X units="km">-2450.5472596992599</X>
                        <Y units="km">-3424.5600818953899</Y>
                        <Z units="km">5329.1405479183604</Z>
                        <X_DOT units="km/s">6.1574129497865204</X_DOT>
                        <Y_DOT units="km/s">-4.5568583726283203</Y_DOT>
                        <Z_DOT units="km/s">-0.092609819529499995</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-354T04:02:30.000Z</EPOCH>
                        <X units="km">-2810.8303252303599</X>
                        <Y units="km">5304.29194327609</Y>
                        <Z units="km">-3190.59058579668</Z>
                        <X_DOT units="km/s">-5.9450151103578399</X_DOT>
                        <Y_DOT units="km/s">-0.25556001306650999</Y_DOT>
                        <Z_DOT units="km/s">4.8206965803361701</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-354T05:02:30.000Z</EPOCH>
                        <X units="km">5895.8790919024505</X>
                        <Y units="km">-3060.1392447186299</Y>
                        <Z units="km">-1464.82156855617</Z>
                        <X_DOT units="km/s">1.10781541133235</X_DOT>
                        <Y_DOT units="km/s">4.8952552293543903</Y_DOT>
                        <Z_DOT units="km/s">-5.7807344158409402</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-354T06:02:30.000Z</EPOCH>
                        <X units="km">-4371.4708545659296</X>
                        <Y units="km">-1569.60637808043</Y>
                        <Z units="km">4955.0282482603498</Z>
                        <X_DOT units="km/s">4.5714047953344696</X_DOT>
                        <Y_DOT units="km/s">-5.7363616112534803</Y_DOT>
                        <Z_DOT units="km/s">2.2152882738978898</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-354T07:02:30.000Z</EPOCH>
                        <X units="km">-525.046376066883</X>
                        <Y units="km">4994.77126385468</Y>
                        <Z units="km">-4583.4561853019904</Z>
                        <X_DOT units="km/s">-6.6798323785795697</X_DOT>
                        <Y_DOT units="km/s">2.1186617498653399</Y_DOT>
                        <Z_DOT units="km/s">3.0789629428980398</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-354T08:02:30.000Z</EPOCH>
                        <X units="km">5022.28949156215</X>
                        <Y units="km">-4545.1640405004</Y>
                        <Z units="km">607.91773327000703</Z>
                        <X_DOT units="km/s">3.5967675020653398</X_DOT>
                        <Y_DOT units="km/s">3.1667006155573501</Y_DOT>
                        <Z_DOT units="km/s">-5.9727790142214001</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-354T09:02:30.000Z</EPOCH>
                        <X units="km">-5584.6979991097396</X>
                        <Y units="km">558.40569778911197</Y>
                        <Z units="km">3825.7462059511899</Z>
                        <X_DOT units="km/s">2.27271405494555</X_DOT>
                        <Y_DOT units="km/s">-6.0025102573839497</Y_DOT>
                        <Z_DOT units="km/s">4.1877326575319902</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-354T10:02:30.000Z</EPOCH>
                        <X units="km">1825.4991475924201</X>
                        <Y units="km">3877.6044181921702</Y>
                        <Z units="km">-5280.3064509727801</Z>
                        <X_DOT units="km/s">-6.3531428979465199</X_DOT>
                        <Y_DOT units="km/s">4.1734452768644097</Y_DOT>
                        <Z_DOT units="km/s">0.87234795944039001</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-354T11:02:30.000Z</EPOCH>
                        <X units="km">3360.2663254412801</X>
                        <Y units="km">-5312.4883072995799</Y>
                        <Z units="km">2588.6210736930202</Z>
                        <X_DOT units="km/s">5.4976496248988402</X_DOT>
                        <Y_DOT units="km/s">0.90681245884334005</Y_DOT>
                        <Z_DOT units="km/s">-5.2550452838672896</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-354T12:02:30.000Z</EPOCH>
                        <X units="km">-5902.0919155251304</X>
                        <Y units="km">2620.1529919049499</Y>
                        <Z units="km">2111.8331028347202</Z>
                        <X_DOT units="km/s">-0.37035353414793998</X_DOT>
                        <Y_DOT units="km/s">-5.3000345443933101</Y_DOT>
                        <Z_DOT units="km/s">5.5238088915557002</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-354T13:02:30.000Z</EPOCH>
                        <X units="km">3867.57372182682</X>
                        <Y units="km">2124.4575424155601</Y>
                        <Z units="km">-5176.0584631598304</Z>
                        <X_DOT units="km/s">-5.0280538686695699</X_DOT>
                        <Y_DOT units="km/s">5.57691566244538</Y_DOT>
                        <Z_DOT units="km/s">-1.46461862155713</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-354T14:02:30.000Z</EPOCH>
                        <X units="km">1180.8605066550101</X>
                        <Y units="km">-5229.6870815509801</Y>
                        <Z units="km">4175.1591549827799</Z>
                        <X_DOT units="km/s">6.51070270429571</X_DOT>
                        <Y_DOT units="km/s">-1.52306263619684</Y_DOT>
                        <Z_DOT units="km/s">-3.7368499144193699</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-354T15:02:30.000Z</EPOCH>
                        <X units="km">-5279.9496079125502</X>
                        <Y units="km">4277.9408779606601</Y>
                        <Z units="km">76.479162250741993</Z>
                        <X_DOT units="km/s">-2.9309111862595998</X_DOT>
                        <Y_DOT units="km/s">-3.7331634803831002</Y_DOT>
                        <Z_DOT units="km/s">6.0165150799857301</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-354T16:02:30.000Z</EPOCH>
                        <X units="km">5281.7937696489998</X>
                        <Y units="km">12.3874937308697</Y>
                        <Z units="km">-4286.6068652352296</Z>
                        <X_DOT units="km/s">-2.9214805763728302</X_DOT>
                        <Y_DOT units="km/s">6.0989389241598504</Y_DOT>
                        <Z_DOT units="km/s">-3.5798530848799301</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-354T17:02:30.000Z</EPOCH>
                        <X units="km">-1165.4361798878299</X>
                        <Y units="km">-4303.2939270201005</Y>
                        <Z units="km">5125.3330735681402</Z>
                        <X_DOT units="km/s">6.4837093014970604</X_DOT>
                        <Y_DOT units="km/s">-3.73032812940429</Y_DOT>
                        <Z_DOT units="km/s">-1.6505469834889701</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-354T18:02:30.000Z</EPOCH>
                        <X units="km">-3825.3642442677001</X>
                        <Y units="km">5261.9034613861904</Y>
                        <Z units="km">-1970.8240489426</Z>
                        <X_DOT units="km/s">-5.0029726068300002</X_DOT>
                        <Y_DOT units="km/s">-1.548731510489</Y_DOT>
                        <Z_DOT units="km/s">5.5907591621234296</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-354T19:02:30.000Z</EPOCH>
                        <X units="km">5850.2253240824302</X>
                        <Y units="km">-2123.6275022596901</Y>
                        <Z units="km">-2746.3464021465802</Z>
                        <X_DOT units="km/s">-0.36876918121007002</X_DOT>
                        <Y_DOT units="km/s">5.6462586026520398</Y_DOT>
                        <Z_DOT units="km/s">-5.1539910047726698</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-354T20:02:30.000Z</EPOCH>
                        <X units="km">-3306.8723288321198</X>
                        <Y units="km">-2674.2216036807099</Y>
                        <Z units="km">5295.0441800234703</Z>
                        <X_DOT units="km/s">5.4309893339581903</X_DOT>
                        <Y_DOT units="km/s">-5.3601975357001699</Y_DOT>
                        <Z_DOT units="km/s">0.68716986459000995</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-354T21:02:30.000Z</EPOCH>
                        <X units="km">-1777.1129614265701</X>
                        <Y units="km">5407.7494490567797</Y>
                        <Z units="km">-3717.8228607911601</Z>
                        <X_DOT units="km/s">-6.2604903097795201</X_DOT>
                        <Y_DOT units="km/s">0.90401341073314001</Y_DOT>
                        <Z_DOT units="km/s">4.3143438557703302</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-354T22:02:30.000Z</EPOCH>
                        <X units="km">5488.4503477031003</X>
                        <Y units="km">-3939.7816048321502</Y>
                        <Z units="km">-788.84206402914697</Z>
                        <X_DOT units="km/s">2.22301283364658</X_DOT>
                        <Y_DOT units="km/s">4.2801843877715804</Y_DOT>
                        <Z_DOT units="km/s">-5.9460893247002904</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-354T23:02:30.000Z</EPOCH>
                        <X units="km">-4905.7910244496197</X>
                        <Y units="km">-597.57568906496795</Y>
                        <Z units="km">4658.4770213230704</Z>
                        <X_DOT units="km/s">3.5255211393753001</X_DOT>
                        <Y_DOT units="km/s">-6.1443642946186499</Y_DOT>
                        <Z_DOT units="km/s">2.9221226674109801</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-355T00:02:30.000Z</EPOCH>
                        <X units="km">535.291524397682</X>
                        <Y units="km">4684.9870590234104</Y>
                        <Z units="km">-4899.4605815469304</Z>
                        <X_DOT units="km/s">-6.5142288958770598</X_DOT>
                        <Y_DOT units="km/s">3.2324524832307602</Y_DOT>
                        <Z_DOT units="km/s">2.38403090625842</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-355T01:02:30.000Z</EPOCH>
                        <X units="km">4259.8972148827197</X>
                        <Y units="km">-5141.1687479956299</Y>
                        <Z units="km">1289.6960075748</Z>
                        <X_DOT units="km/s">4.4426179381094899</X_DOT>
                        <Y_DOT units="km/s">2.2084817900506599</Y_DOT>
                        <Z_DOT units="km/s">-5.8337064137671604</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-355T02:02:30.000Z</EPOCH>
                        <X units="km">-5711.6053470417201</X>
                        <Y units="km">1596.94919137078</Y>
                        <Z units="km">3311.6062652866699</Z>
                        <X_DOT units="km/s">1.07559007658961</X_DOT>
                        <Y_DOT units="km/s">-5.94672496221978</Y_DOT>
                        <Z_DOT units="km/s">4.7140348230670499</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-355T03:02:30.000Z</EPOCH>
                        <X units="km">2741.6093395196999</X>
                        <Y units="km">3202.5072456313301</Y>
                        <Z units="km">-5336.9537541545496</Z>
                        <X_DOT units="km/s">-5.7357704901012196</X_DOT>
                        <Y_DOT units="km/s">5.06196275354778</Y_DOT>
                        <Z_DOT units="km/s">0.095265588334070006</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-355T04:02:30.000Z</EPOCH>
                        <X units="km">2367.45247415941</X>
                        <Y units="km">-5526.58241652381</Y>
                        <Z units="km">3171.1901267845201</Z>
                        <X_DOT units="km/s">5.9374616674565504</X_DOT>
                        <Y_DOT units="km/s">-0.23967235265355999</Y_DOT>
                        <Z_DOT units="km/s">-4.8324433164088099</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-355T05:02:30.000Z</EPOCH>
                        <X units="km">-5602.5865098061404</X>
                        <Y units="km">3555.6262830771002</Y>
                        <Z units="km">1459.58429238546</Z>
                        <X_DOT units="km/s">-1.5244528663275601</X_DOT>
                        <Y_DOT units="km/s">-4.7879865499841703</Y_DOT>
                        <Z_DOT units="km/s">5.7877079477540603</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-355T06:02:30.000Z</EPOCH>
                        <X units="km">4494.0242073053196</X>
                        <Y units="km">1192.86828243985</Y>
                        <Z units="km">-4964.84364083332</Z>
                        <X_DOT units="km/s">-4.0597841210766301</X_DOT>
                        <Y_DOT units="km/s">6.0975740682439197</Y_DOT>
                        <Z_DOT units="km/s">-2.2059551181036201</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-355T07:02:30.000Z</EPOCH>
                        <X units="km">117.758620559439</X>
                        <Y units="km">-5027.5070242325301</Y>
                        <Z units="km">4569.1843819034202</Z>
                        <X_DOT units="km/s">6.47634224319998</X_DOT>
                        <Y_DOT units="km/s">-2.6723255771814398</Y_DOT>
                        <Z_DOT units="km/s">-3.0960892605038901</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-355T08:02:30.000Z</EPOCH>
                        <X units="km">-4604.1328533360102</X>
                        <Y units="km">4960.90865971942</Y>
                        <Z units="km">-614.88133563216002</Z>
                        <X_DOT units="km/s">-3.8582228338714901</X_DOT>
                        <Y_DOT units="km/s">-2.8466195272356498</Y_DOT>
                        <Z_DOT units="km/s">5.9776079630912404</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-355T09:02:30.000Z</EPOCH>
                        <X units="km">5520.7130485421503</X>
                        <Y units="km">-1027.9842326077501</Y>
                        <Z units="km">-3839.77239587642</Z>
                        <X_DOT units="km/s">-1.75583556977929</X_DOT>
                        <Y_DOT units="km/s">6.1681002933381199</Y_DOT>
                        <Z_DOT units="km/s">-4.1741340322565499</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-355T10:02:30.000Z</EPOCH>
                        <X units="km">-2131.15428428106</X>
                        <Y units="km">-3715.2951387255198</Y>
                        <Z units="km">5271.7602747496103</Z>
                        <X_DOT units="km/s">5.9832777437598104</X_DOT>
                        <Y_DOT units="km/s">-4.7007527335462296</Y_DOT>
                        <Z_DOT units="km/s">-0.88823755998020004</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-355T11:06:28.000Z</EPOCH>
                        <X units="km">-4085.3355910386199</X>
                        <Y units="km">5282.1123023441996</Y>
                        <Z units="km">-1267.9980651764599</Z>
                        <X_DOT units="km/s">-4.4957284190625204</X_DOT>
                        <Y_DOT units="km/s">-2.08036108375109</Y_DOT>
                        <Z_DOT units="km/s">5.8447954997975904</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-355T12:06:28.000Z</EPOCH>
                        <X units="km">5651.8108711545401</X>
                        <Y units="km">-1761.4495097507699</Y>
                        <Z units="km">-3351.4153425115701</Z>
                        <X_DOT units="km/s">-0.90757304034286002</X_DOT>
                        <Y_DOT units="km/s">5.9881934885015102</Y_DOT>
                        <Z_DOT units="km/s">-4.6780394661902198</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-355T13:06:28.000Z</EPOCH>
                        <X units="km">-2807.7700875772198</X>
                        <Y units="km">-3138.1252975849702</Y>
                        <Z units="km">5328.9587604232102</Z>
                        <X_DOT units="km/s">5.5818041726096999</X_DOT>
                        <Y_DOT units="km/s">-5.24543357773707</Y_DOT>
                        <Z_DOT units="km/s">-0.14381661449621999</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-355T14:06:28.000Z</EPOCH>
                        <X units="km">-2187.4112052913501</X>
                        <Y units="km">5611.0281384974896</Y>
                        <Z units="km">-3154.4593162413698</Z>
                        <X_DOT units="km/s">-5.9098833871867704</X_DOT>
                        <Y_DOT units="km/s">0.41915973396192002</Y_DOT>
                        <Z_DOT units="km/s">4.8520977858455803</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-355T15:06:28.000Z</EPOCH>
                        <X units="km">5490.4653178747703</X>
                        <Y units="km">-3721.0178641964499</Y>
                        <Z units="km">-1509.58327052799</Z>
                        <X_DOT units="km/s">1.64332789414171</X_DOT>
                        <Y_DOT units="km/s">4.7589074062920602</Y_DOT>
                        <Z_DOT units="km/s">-5.76719304632622</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-355T16:06:28.000Z</EPOCH>
                        <X units="km">-4500.2481700017297</X>
                        <Y units="km">-1070.67405477584</Y>
                        <Z units="km">4972.3886629423796</Z>
                        <X_DOT units="km/s">3.88061754120289</X_DOT>
                        <Y_DOT units="km/s">-6.2414266854314198</Y_DOT>
                        <Z_DOT units="km/s">2.1674516837451501</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-355T17:06:28.000Z</EPOCH>
                        <X units="km">39.677906650587097</X>
                        <Y units="km">5043.0949551338899</Y>
                        <Z units="km">-4560.74191837132</Z>
                        <X_DOT units="km/s">-6.3710032304920903</X_DOT>
                        <Y_DOT units="km/s">2.8702689843687601</Y_DOT>
                        <Z_DOT units="km/s">3.1236193067718099</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-355T18:06:28.000Z</EPOCH>
                        <X units="km">4460.1149334377196</X>
                        <Y units="km">-5103.2070001191796</Y>
                        <Z units="km">561.78263995284601</Z>
                        <X_DOT units="km/s">3.9123228794984199</X_DOT>
                        <Y_DOT units="km/s">2.7527443520819799</Y_DOT>
                        <Z_DOT units="km/s">-5.9795348168394602</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-355T19:06:28.000Z</EPOCH>
                        <X units="km">-5461.9077683159703</X>
                        <Y units="km">1189.1362084469699</Y>
                        <Z units="km">3857.8920280324101</Z>
                        <X_DOT units="km/s">1.5768886227135299</X_DOT>
                        <Y_DOT units="km/s">-6.2466274010125504</Y_DOT>
                        <Z_DOT units="km/s">4.1513517534204096</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-355T20:06:28.000Z</EPOCH>
                        <X units="km">2239.3883842648202</X>
                        <Y units="km">3662.6876647148702</Y>
                        <Z units="km">-5274.7139528192001</Z>
                        <X_DOT units="km/s">-5.81807491908598</X_DOT>
                        <Y_DOT units="km/s">4.8819706712422102</Y_DOT>
                        <Z_DOT units="km/s">0.9242696164552</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-355T21:06:28.000Z</EPOCH>
                        <X units="km">2731.4929161415498</X>
                        <Y units="km">-5680.3948157921805</Y>
                        <Z units="km">2547.2387436068502</Z>
                        <X_DOT units="km/s">5.5391563532597603</X_DOT>
                        <Y_DOT units="km/s">0.28508523790938001</Y_DOT>
                        <Z_DOT units="km/s">-5.2817212501038897</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-355T22:06:28.000Z</EPOCH>
                        <X units="km">-5545.2854860975303</X>
                        <Y units="km">3279.78589183946</Y>
                        <Z units="km">2155.13809915505</Z>
                        <X_DOT units="km/s">-0.95830642728085003</X_DOT>
                        <Y_DOT units="km/s">-5.2478021777012902</Y_DOT>
                        <Z_DOT units="km/s">5.5037229191888501</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-355T23:06:28.000Z</EPOCH>
                        <X units="km">4063.9746694181199</X>
                        <Y units="km">1683.6210899038299</Y>
                        <Z units="km">-5188.2924927415797</Z>
                        <X_DOT units="km/s">-4.3499635808937898</X_DOT>
                        <Y_DOT units="km/s">6.1319266208863503</Y_DOT>
                        <Z_DOT units="km/s">-1.41353788692936</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-356T00:06:28.000Z</EPOCH>
                        <X units="km">584.42062678614002</X>
                        <Y units="km">-5352.45115090747</Y>
                        <Z units="km">4145.8199566890898</Z>
                        <X_DOT units="km/s">6.2699579990549896</X_DOT>
                        <Y_DOT units="km/s">-2.2530733482395702</Y_DOT>
                        <Z_DOT units="km/s">-3.7790909972376001</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-356T01:06:28.000Z</EPOCH>
                        <X units="km">-4743.8582482305401</X>
                        <Y units="km">4863.8998281920103</Y>
                        <Z units="km">123.039209510769</Z>
                        <X_DOT units="km/s">-3.3173778586577698</X_DOT>
                        <Y_DOT units="km/s">-3.39534936209663</Y_DOT>
                        <Z_DOT units="km/s">6.0167269893481201</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-356T02:06:28.000Z</EPOCH>
                        <X units="km">5226.77293849744</X>
                        <Y units="km">-583.37720265662301</Y>
                        <Z units="km">-4315.1609764594596</Z>
                        <X_DOT units="km/s">-2.2069222089801399</X_DOT>
                        <Y_DOT units="km/s">6.4148412063646703</Y_DOT>
                        <Z_DOT units="km/s">-3.5377006540584</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-356T03:06:28.000Z</EPOCH>
                        <X units="km">-1633.6970498969399</X>
                        <Y units="km">-4163.5091054225104</Y>
                        <Z units="km">5112.6277936548804</Z>
                        <X_DOT units="km/s">5.9964639737729497</X_DOT>
                        <Y_DOT units="km/s">-4.4528533814362499</Y_DOT>
                        <Z_DOT units="km/s">-1.7019911373141601</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-356T04:06:28.000Z</EPOCH>
                        <X units="km">-3194.4626122472901</X>
                        <Y units="km">5681.5467027674804</Y>
                        <Z units="km">-1927.7151183061401</Z>
                        <X_DOT units="km/s">-5.1223864735285698</X_DOT>
                        <Y_DOT units="km/s">-0.98193699904297005</Y_DOT>
                        <Z_DOT units="km/s">5.6113511498918003</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-356T05:06:28.000Z</EPOCH>
                        <X units="km">5549.4501060900802</X>
                        <Y units="km">-2777.5854221580898</Y>
                        <Z units="km">-2787.5543563880901</Z>
                        <X_DOT units="km/s">0.26666178223325998</X_DOT>
                        <Y_DOT units="km/s">5.6760889964607601</Y_DOT>
                        <Z_DOT units="km/s">-5.1268648675745103</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-356T06:06:28.000Z</EPOCH>
                        <X units="km">-3569.4596860644601</X>
                        <Y units="km">-2297.68469728233</Y>
                        <Z units="km">5301.2207893435098</Z>
                        <X_DOT units="km/s">4.7726466155834704</X_DOT>
                        <Y_DOT units="km/s">-5.9599630222989504</Y_DOT>
                        <Z_DOT units="km/s">0.63343904096689996</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-356T07:06:28.000Z</EPOCH>
                        <X units="km">-1152.1554256838699</X>
                        <Y units="km">5596.5087687616096</Y>
                        <Z units="km">-3684.0579867187198</Z>
                        <X_DOT units="km/s">-6.0914930058694798</X_DOT>
                        <Y_DOT units="km/s">1.6061249635241699</Y_DOT>
                        <Z_DOT units="km/s">4.35240025891967</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-356T08:06:28.000Z</EPOCH>
                        <X units="km">4988.0597408301001</X>
                        <Y units="km">-4548.6046785502103</Y>
                        <Z units="km">-836.67210679994503</Z>
                        <X_DOT units="km/s">2.67736499641217</X_DOT>
                        <Y_DOT units="km/s">4.0222064807754698</Y_DOT>
                        <Z_DOT units="km/s">-5.9385705539962297</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-356T09:06:28.000Z</EPOCH>
                        <X units="km">-4918.8591938940299</X>
                        <Y units="km">-45.970977568615702</Y>
                        <Z units="km">4682.37352485063</Z>
                        <X_DOT units="km/s">2.7996454388548302</X_DOT>
                        <Y_DOT units="km/s">-6.5286366222901</Y_DOT>
                        <Z_DOT units="km/s">2.8747391869177199</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-356T10:09:08.000Z</EPOCH>
                        <X units="km">69.414547229953399</X>
                        <Y units="km">5171.2413211680896</Y>
                        <Z units="km">-4414.6772618949799</Z>
                        <X_DOT units="km/s">-6.1949407026362797</X_DOT>
                        <Y_DOT units="km/s">2.9639929206567102</Y_DOT>
                        <Z_DOT units="km/s">3.3802612558435001</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-356T11:09:08.000Z</EPOCH>
                        <X units="km">4317.6856758741596</X>
                        <Y units="km">-5246.5370068708999</Y>
                        <Z units="km">291.36350086578801</Z>
                        <X_DOT units="km/s">3.8312521872615801</X_DOT>
                        <Y_DOT units="km/s">2.81172252422681</Y_DOT>
                        <Z_DOT units="km/s">-6.0043295018567102</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-356T12:09:08.000Z</EPOCH>
                        <X units="km">-5318.11015182551</X>
                        <Y units="km">1234.6858519534601</Y>
                        <Z units="km">4040.0025722489499</Z>
                        <X_DOT units="km/s">1.49793110146984</X_DOT>
                        <Y_DOT units="km/s">-6.4099781018486697</Y_DOT>
                        <Z_DOT units="km/s">3.9249007611792499</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-356T13:09:08.000Z</EPOCH>
                        <X units="km">2207.7480560731401</X>
                        <Y units="km">3749.5632471163799</Y>
                        <Z units="km">-5226.6753787778198</Z>
                        <X_DOT units="km/s">-5.6410861272098503</X_DOT>
                        <Y_DOT units="km/s">5.0219365307661601</Y_DOT>
                        <Z_DOT units="km/s">1.22416840667227</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-356T14:09:08.000Z</EPOCH>
                        <X units="km">2625.5128455014201</X>
                        <Y units="km">-5831.5048463351004</Y>
                        <Z units="km">2306.3155814493198</Z>
                        <X_DOT units="km/s">5.4028121236687801</X_DOT>
                        <Y_DOT units="km/s">0.27882370513520999</Y_DOT>
                        <Z_DOT units="km/s">-5.4216139385820004</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-356T15:09:08.000Z</EPOCH>
                        <X units="km">-5384.6920824383196</X>
                        <Y units="km">3374.9238985404099</Y>
                        <Z units="km">2400.9318481488899</Z>
                        <X_DOT units="km/s">-0.96917425583349004</X_DOT>
                        <Y_DOT units="km/s">-5.3794862777847001</Y_DOT>
                        <Z_DOT units="km/s">5.3730956276397404</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-356T16:12:00.000Z</EPOCH>
                        <X units="km">3182.3374527516598</X>
                        <Y units="km">2762.5559125118398</Y>
                        <Z units="km">-5338.5230077878196</Z>
                        <X_DOT units="km/s">-4.9789878139876</X_DOT>
                        <Y_DOT units="km/s">5.80824455474544</Y_DOT>
                        <Z_DOT units="km/s">0.041785835264249997</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-356T17:12:00.000Z</EPOCH>
                        <X units="km">1565.0497763892199</X>
                        <Y units="km">-5783.7469745385097</Y>
                        <Z units="km">3209.3220262515201</Z>
                        <X_DOT units="km/s">5.8678673184752697</X_DOT>
                        <Y_DOT units="km/s">-1.08651528512079</Y_DOT>
                        <Z_DOT units="km/s">-4.8013712833753699</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-356T18:12:00.000Z</EPOCH>
                        <X units="km">-5061.5295284337499</X>
                        <Y units="km">4306.2552200976897</Y>
                        <Z units="km">1413.2142589735099</Z>
                        <X_DOT units="km/s">-2.1990733356240302</X_DOT>
                        <Y_DOT units="km/s">-4.4983902766223496</Y_DOT>
                        <Z_DOT units="km/s">5.8032781843200603</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-356T19:12:00.000Z</EPOCH>
                        <X units="km">4637.5199994258801</X>
                        <Y units="km">531.40408696295299</Y>
                        <Z units="km">-4948.38730010992</Z>
                        <X_DOT units="km/s">-3.1657122991405102</X_DOT>
                        <Y_DOT units="km/s">6.5886646897909298</Y_DOT>
                        <Z_DOT units="km/s">-2.2558318458694702</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-356T20:12:00.000Z</EPOCH>
                        <X units="km">-599.32042284531701</X>
                        <Y units="km">-4969.9174954604896</Y>
                        <Z units="km">4593.5019628189202</Z>
                        <X_DOT units="km/s">6.0572221082536402</X_DOT>
                        <Y_DOT units="km/s">-3.5610273423982801</Y_DOT>
                        <Z_DOT units="km/s">-3.0509477014200499</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-356T21:12:00.000Z</EPOCH>
                        <X units="km">-3868.9527166481698</X>
                        <Y units="km">5547.8096806029398</Y>
                        <Z units="km">-663.13289890332805</Z>
                        <X_DOT units="km/s">-4.2412896359110599</X_DOT>
                        <Y_DOT units="km/s">-2.2508890143635001</Y_DOT>
                        <Z_DOT units="km/s">5.9719334224967602</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-356T22:12:00.000Z</EPOCH>
                        <X units="km">5341.5805915259898</X>
                        <Y units="km">-1804.05176490345</Y>
                        <Z units="km">-3807.6376273068399</Z>
                        <X_DOT units="km/s">-0.86661555733713003</X_DOT>
                        <Y_DOT units="km/s">6.3281894651712003</Y_DOT>
                        <Z_DOT units="km/s">-4.2128242783773704</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-356T23:15:00.000Z</EPOCH>
                        <X units="km">-1649.08763481234</X>
                        <Y units="km">-4267.5902383271196</Y>
                        <Z units="km">5021.2911909407503</Z>
                        <X_DOT units="km/s">5.7706000921776601</X_DOT>
                        <Y_DOT units="km/s">-4.6159624005943298</Y_DOT>
                        <Z_DOT units="km/s">-2.0189465396731698</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-357T00:15:00.000Z</EPOCH>
                        <X units="km">-3025.2250306548499</X>
                        <Y units="km">5858.64859431082</Y>
                        <Z units="km">-1649.8170098696401</Z>
                        <X_DOT units="km/s">-4.9989023942872004</X_DOT>
                        <Y_DOT units="km/s">-0.97558766216377002</Y_DOT>
                        <Z_DOT units="km/s">5.7234119734343398</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-357T01:15:00.000Z</EPOCH>
                        <X units="km">5359.2675613224501</X>
                        <Y units="km">-2889.95481934897</Y>
                        <Z units="km">-3035.11815197347</Z>
                        <X_DOT units="km/s">0.34369617455904999</X_DOT>
                        <Y_DOT units="km/s">5.8298775551541704</Y_DOT>
                        <Z_DOT units="km/s">-4.9454526123748996</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-357T02:15:00.000Z</EPOCH>
                        <X units="km">-3507.9168576827201</X>
                        <Y units="km">-2338.4099397678001</Y>
                        <Z units="km">5324.2405704063704</Z>
                        <X_DOT units="km/s">4.55468080650075</X_DOT>
                        <Y_DOT units="km/s">-6.1534519863170196</Y_DOT>
                        <Z_DOT units="km/s">0.30215590497297001</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-357T03:15:00.000Z</EPOCH>
                        <X units="km">-1035.48812616748</X>
                        <Y units="km">5756.2152060593498</Y>
                        <Z units="km">-3466.0789501537702</Z>
                        <X_DOT units="km/s">-5.9037314741829601</X_DOT>
                        <Y_DOT units="km/s">1.6877070727338701</Y_DOT>
                        <Z_DOT units="km/s">4.5752836211538002</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-357T04:15:00.000Z</EPOCH>
                        <X units="km">4784.6518142019604</X>
                        <Y units="km">-4702.3219974140602</Y>
                        <Z units="km">-1126.7898226954201</Z>
                        <X_DOT units="km/s">2.6667961168801102</X_DOT>
                        <Y_DOT units="km/s">4.1163492814293496</Y_DOT>
                        <Z_DOT units="km/s">-5.8779826448991201</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-357T05:15:00.000Z</EPOCH>
                        <X units="km">-4787.0254473865798</X>
                        <Y units="km">-20.438295983301099</Y>
                        <Z units="km">4816.7260031076103</Z>
                        <X_DOT units="km/s">2.6240636442287602</X_DOT>
                        <Y_DOT units="km/s">-6.7227307703653301</Y_DOT>
                        <Z_DOT units="km/s">2.5780075071491102</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-357T06:15:00.000Z</EPOCH>
                        <X units="km">1098.2162340746499</X>
                        <Y units="km">4735.7808506364299</Y>
                        <Z units="km">-4754.4338159380104</Z>
                        <X_DOT units="km/s">-5.8565473269476502</X_DOT>
                        <Y_DOT units="km/s">4.0981753651244803</Y_DOT>
                        <Z_DOT units="km/s">2.7349391404776502</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-357T07:15:00.000Z</EPOCH>
                        <X units="km">3453.01622400099</X>
                        <Y units="km">-5780.8428474187704</Y>
                        <Z units="km">952.46754474799297</Z>
                        <X_DOT units="km/s">4.5427857427783103</X_DOT>
                        <Y_DOT units="km/s">1.7303779676412701</Y_DOT>
                        <Z_DOT units="km/s">-5.9167856277807402</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-357T08:15:00.000Z</EPOCH>
                        <X units="km">-5288.0282200837</X>
                        <Y units="km">2320.8633386549</Y>
                        <Z units="km">3575.0730329706498</Z>
                        <X_DOT units="km/s">0.29115289012835999</X_DOT>
                        <Y_DOT units="km/s">-6.2240712335591803</Y_DOT>
                        <Z_DOT units="km/s">4.4634580269619297</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-357T09:15:00.000Z</EPOCH>
                        <X units="km">3035.7383543267802</X>
                        <Y units="km">2953.5063324176999</Y>
                        <Z units="km">-5321.7395243845504</Z>
                        <X_DOT units="km/s">-4.8770983885988999</X_DOT>
                        <Y_DOT units="km/s">5.8743290589301704</Y_DOT>
                        <Z_DOT units="km/s">0.48245116764259999</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-357T10:15:00.000Z</EPOCH>
                        <X units="km">1582.5266499710301</X>
                        <Y units="km">-5946.8231356301403</Y>
                        <Z units="km">2887.4523027351702</Z>
                        <X_DOT units="km/s">5.6748627338769904</X_DOT>
                        <Y_DOT units="km/s">-0.95413456192812995</Y_DOT>
                        <Z_DOT units="km/s">-5.0549180608622999</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-357T11:15:00.000Z</EPOCH>
                        <X units="km">-4936.3900848978901</X>
                        <Y units="km">4312.08348459843</Y>
                        <Z units="km">1787.3868381461</Z>
                        <X_DOT units="km/s">-2.0663949539787598</X_DOT>
                        <Y_DOT units="km/s">-4.7251242624290004</Y_DOT>
                        <Z_DOT units="km/s">5.6701856748943698</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-357T12:15:00.000Z</EPOCH>
                        <X units="km">4468.8691215963499</X>
                        <Y units="km">687.16363205585299</Y>
                        <Z units="km">-5082.3221414892296</Z>
                        <X_DOT units="km/s">-3.1330050224812398</X_DOT>
                        <Y_DOT units="km/s">6.7315015714189999</Y_DOT>
                        <Z_DOT units="km/s">-1.8412650516472899</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-357T13:15:00.000Z</EPOCH>
                        <X units="km">-520.25911325207505</X>
                        <Y units="km">-5165.8217161891098</Y>
                        <Z units="km">4382.7839988365004</Z>
                        <X_DOT units="km/s">5.8866675771075396</X_DOT>
                        <Y_DOT units="km/s">-3.50802334452725</Y_DOT>
                        <Z_DOT units="km/s">-3.4235784453107998</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-357T14:15:00.000Z</EPOCH>
                        <X units="km">-3797.7479590429698</X>
                        <Y units="km">5629.1130461850698</Y>
                        <Z units="km">-272.03218136248603</Z>
                        <X_DOT units="km/s">-4.0665923520093603</X_DOT>
                        <Y_DOT units="km/s">-2.4599490830665798</Y_DOT>
                        <Z_DOT units="km/s">6.0114052578085699</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-357T15:15:00.000Z</EPOCH>
                        <X units="km">5175.3948124622402</X>
                        <Y units="km">-1706.04838333711</Y>
                        <Z units="km">-4072.6498000508</Z>
                        <X_DOT units="km/s">-0.90802409871091005</X_DOT>
                        <Y_DOT units="km/s">6.5276707920429899</Y_DOT>
                        <Z_DOT units="km/s">-3.88673431158246</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-357T16:15:00.000Z</EPOCH>
                        <X units="km">-2516.8829050438399</X>
                        <Y units="km">-3556.5113323011201</Y>
                        <Z units="km">5210.6190055765101</Z>
                        <X_DOT units="km/s">5.15530076301396</X_DOT>
                        <Y_DOT units="km/s">-5.5221697119597204</Y_DOT>
                        <Z_DOT units="km/s">-1.2719923256676999</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-357T17:15:00.000Z</EPOCH>
                        <X units="km">-2062.1069341545899</X>
                        <Y units="km">6058.7609027347498</Y>
                        <Z units="km">-2290.5599448900198</Z>
                        <X_DOT units="km/s">-5.3930329442845899</X_DOT>
                        <Y_DOT units="km/s">0.21384499263191001</Y_DOT>
                        <Z_DOT units="km/s">5.4355837035191703</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-357T18:15:00.000Z</EPOCH>
                        <X units="km">5049.4815492503303</X>
                        <Y units="km">-3847.9320730335899</Y>
                        <Z units="km">-2445.2020082139702</Z>
                        <X_DOT units="km/s">1.4415820356756801</X_DOT>
                        <Y_DOT units="km/s">5.2849125690217198</Y_DOT>
                        <Z_DOT units="km/s">-5.3450472774383302</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-357T19:15:00.000Z</EPOCH>
                        <X units="km">-4090.0149493010999</X>
                        <Y units="km">-1368.0666968426201</Y>
                        <Z units="km">5245.3824260959</Z>
                        <X_DOT units="km/s">3.6070677743164699</X_DOT>
                        <Y_DOT units="km/s">-6.6746260497965499</Y_DOT>
                        <Z_DOT units="km/s">1.0736947419515801</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-357T20:15:00.000Z</EPOCH>
                        <X units="km">-14.8410834401089</X>
                        <Y units="km">5527.0164764464298</Y>
                        <Z units="km">-3960.0053346359</Z>
                        <X_DOT units="km/s">-5.8398204852878299</X_DOT>
                        <Y_DOT units="km/s">2.8693131021109699</Y_DOT>
                        <Z_DOT units="km/s">4.0341133812410597</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-357T21:15:00.000Z</EPOCH>
                        <X units="km">4118.1237325276697</X>
                        <Y units="km">-5395.3487628255898</Y>
                        <Z units="km">-446.27162046158202</Z>
                        <X_DOT units="km/s">3.5393607465758001</X_DOT>
                        <Y_DOT units="km/s">3.1904965801443299</Y_DOT>
                        <Z_DOT units="km/s">-5.9926305299367097</Z_DOT>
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
                        <EPOCH>2021-357T23:15:00.000Z</EPOCH>
                        <X units="km">2014.2164966509899</X>
                        <Y units="km">4112.1328381800604</Y>
                        <Z units="km">-5028.0614115175704</Z>
                        <X_DOT units="km/s">-5.3477682547706804</X_DOT>
                        <Y_DOT units="km/s">5.0856995179219604</Y_DOT>
                        <Z_DOT units="km/s">2.0223192204585199</Z_DOT>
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
                        <EPOCH>2021-358T01:15:00.000Z</EPOCH>
                        <X units="km">-5082.6702459155504</X>
                        <Y units="km">3330.5527461520701</Y>
                        <Z units="km">3034.5165081221398</Z>
                        <X_DOT units="km/s">-0.83583983772250003</X_DOT>
                        <Y_DOT units="km/s">-5.7940387271627198</Y_DOT>
                        <Z_DOT units="km/s">4.9482889222496</Z_DOT>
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
                        <EPOCH>2021-358T03:15:28.908Z</EPOCH>
                        <X units="km">744.92911533693996</X>
                        <Y units="km">-5896.3137077502497</Y>
                        <Z units="km">3294.9103878026199</Z>
                        <X_DOT units="km/s">5.7094366478093201</X_DOT>
                        <Y_DOT units="km/s">-1.9291221059601</Y_DOT>
                        <Z_DOT units="km/s">-4.7284782094142903</Z_DOT>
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
                        <EPOCH>2021-358T05:15:28.908Z</EPOCH>
                        <X units="km">4698.2027710566199</X>
                        <Y units="km">-140.000849521313</Y>
                        <Z units="km">-4912.7298238642597</Z>
                        <X_DOT units="km/s">-2.2526351535539102</X_DOT>
                        <Y_DOT units="km/s">6.9266309412708598</Y_DOT>
                        <Z_DOT units="km/s">-2.3480950807842702</Z_DOT>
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
                        <EPOCH>2021-358T07:15:28.908Z</EPOCH>
                        <X units="km">-3111.78257578277</X>
                        <Y units="km">5996.0935333245598</Y>
                        <Z units="km">-729.51692571605304</Z>
                        <X_DOT units="km/s">-4.5293936640621997</X_DOT>
                        <Y_DOT units="km/s">-1.6292628955187101</Y_DOT>
                        <Z_DOT units="km/s">5.9629695844442097</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T08:15:28.908Z</EPOCH>
                        <X units="km">5078.7944825651402</X>
                        <Y units="km">-2506.7336591287599</Y>
                        <Z units="km">-3762.8993526346699</Z>
                        <X_DOT units="km/s">-0.022721917832939999</X_DOT>
                        <Y_DOT units="km/s">6.3570545148740703</Y_DOT>
                        <Z_DOT units="km/s">-4.2634892508203901</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T09:15:28.908Z</EPOCH>
                        <X units="km">-3076.3508906829602</X>
                        <Y units="km">-2951.94567450673</Y>
                        <Z units="km">5286.2426633676996</Z>
                        <X_DOT units="km/s">4.5344814867821599</X_DOT>
                        <Y_DOT units="km/s">-6.1254775810978099</Y_DOT>
                        <Z_DOT units="km/s">-0.77720738174533999</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T10:15:28.908Z</EPOCH>
                        <X units="km">-1295.28946302498</X>
                        <Y units="km">6112.5940921810698</Y>
                        <Z units="km">-2673.2813327922599</Z>
                        <X_DOT units="km/s">-5.50704501551124</X_DOT>
                        <Y_DOT units="km/s">1.10755231936508</Y_DOT>
                        <Z_DOT units="km/s">5.20803250216637</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T11:15:28.908Z</EPOCH>
                        <X units="km">4661.07146427512</X>
                        <Y units="km">-4503.5740368747502</Y>
                        <Z units="km">-2055.9203843355999</Z>
                        <X_DOT units="km/s">2.1898265666501802</X_DOT>
                        <Y_DOT units="km/s">4.7983181454435897</Y_DOT>
                        <Z_DOT units="km/s">-5.55068561026519</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T12:15:28.908Z</EPOCH>
                        <X units="km">-4375.0174855327396</X>
                        <Y units="km">-632.476775990742</Y>
                        <Z units="km">5154.8319406965102</Z>
                        <X_DOT units="km/s">2.8138336465579998</X_DOT>
                        <Y_DOT units="km/s">-6.9591568760300397</Y_DOT>
                        <Z_DOT units="km/s">1.53440434579202</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T13:15:28.908Z</EPOCH>
                        <X units="km">703.537951422231</X>
                        <Y units="km">5281.9850783888996</Y>
                        <Z units="km">-4219.4709779367704</Z>
                        <X_DOT units="km/s">-5.6100015060514101</X_DOT>
                        <Y_DOT units="km/s">3.6864907224522598</Y_DOT>
                        <Z_DOT units="km/s">3.6828944565197599</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T14:15:28.908Z</EPOCH>
                        <X units="km">3518.73782835464</X>
                        <Y units="km">-5817.1216091858596</Y>
                        <Z units="km">-44.499898144987498</Z>
                        <X_DOT units="km/s">4.0375109400986497</X_DOT>
                        <Y_DOT units="km/s">2.48356275070193</Y_DOT>
                        <Z_DOT units="km/s">-6.0158812679303697</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T15:15:28.908Z</EPOCH>
                        <X units="km">-4974.06236285659</X>
                        <Y units="km">1799.94566487565</Y>
                        <Z units="km">4258.9209536626804</Z>
                        <X_DOT units="km/s">0.67041311203139997</X_DOT>
                        <Y_DOT units="km/s">-6.7212838836723003</Y_DOT>
                        <Z_DOT units="km/s">3.6193513332347802</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T16:15:28.908Z</EPOCH>
                        <X units="km">2571.3537895857198</X>
                        <Y units="km">3628.94183080636</Y>
                        <Z units="km">-5140.7426777678402</Z>
                        <X_DOT units="km/s">-4.8347171693766597</X_DOT>
                        <Y_DOT units="km/s">5.7095309464812898</Y_DOT>
                        <Z_DOT units="km/s">1.6153530783274499</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T17:15:28.908Z</EPOCH>
                        <X units="km">1837.11966941063</X>
                        <Y units="km">-6239.4426269931901</Y>
                        <Z units="km">1973.3859231619899</Z>
                        <X_DOT units="km/s">5.2335395616860003</X_DOT>
                        <Y_DOT units="km/s">-0.23347960650239</Y_DOT>
                        <Z_DOT units="km/s">-5.58832428781455</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T18:15:28.908Z</EPOCH>
                        <X units="km">-4786.1786227604298</X>
                        <Y units="km">3971.2968409700202</Y>
                        <Z units="km">2730.1589766033198</Z>
                        <X_DOT units="km/s">-1.5585632225771</X_DOT>
                        <Y_DOT units="km/s">-5.4399216163992703</Y_DOT>
                        <Z_DOT units="km/s">5.1697441894890597</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T19:15:28.908Z</EPOCH>
                        <X units="km">4017.1261302744501</X>
                        <Y units="km">1404.52315759816</Y>
                        <Z units="km">-5302.0478275831601</Z>
                        <X_DOT units="km/s">-3.3128335276216698</X_DOT>
                        <Y_DOT units="km/s">6.86373794040116</Y_DOT>
                        <Z_DOT units="km/s">-0.68840478823967999</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T20:15:28.908Z</EPOCH>
                        <X units="km">-114.754806257159</X>
                        <Y units="km">-5698.9678655525004</Y>
                        <Z units="km">3698.22836232284</Z>
                        <X_DOT units="km/s">5.5957178445920999</X_DOT>
                        <Y_DOT units="km/s">-2.9324781904284398</Y_DOT>
                        <Z_DOT units="km/s">-4.3320997007852</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T21:15:28.908Z</EPOCH>
                        <X units="km">-3847.9921180134702</X>
                        <Y units="km">5541.9221354132096</Y>
                        <Z units="km">795.80386362821196</Z>
                        <X_DOT units="km/s">-3.5204457694850202</X_DOT>
                        <Y_DOT units="km/s">-3.3046552880560101</Y_DOT>
                        <Z_DOT units="km/s">5.9523310216421601</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T22:15:28.908Z</EPOCH>
                        <X units="km">4819.73356817903</X>
                        <Y units="km">-1052.6750042276201</Y>
                        <Z units="km">-4679.3350021881197</Z>
                        <X_DOT units="km/s">-1.28821152732203</X_DOT>
                        <Y_DOT units="km/s">6.9676903903194001</Y_DOT>
                        <Z_DOT units="km/s">-2.8910466403158002</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-358T23:15:28.908Z</EPOCH>
                        <X units="km">-2028.66344356236</X>
                        <Y units="km">-4272.4801380426798</Y>
                        <Z units="km">4875.3300293031298</Z>
                        <X_DOT units="km/s">5.0753434647916196</X_DOT>
                        <Y_DOT units="km/s">-5.1961177315408298</Y_DOT>
                        <Z_DOT units="km/s">-2.4334677113571699</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-359T00:15:28.908Z</EPOCH>
                        <X units="km">-2313.70239229752</X>
                        <Y units="km">6263.9750988365604</Y>
                        <Z units="km">-1257.2251470476599</Z>
                        <X_DOT units="km/s">-4.9072504344093</X_DOT>
                        <Y_DOT units="km/s">-0.64241555621798996</Y_DOT>
                        <Z_DOT units="km/s">5.8502870953301898</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-359T01:15:28.908Z</EPOCH>
                        <X units="km">4858.5173756304803</X>
                        <Y units="km">-3363.7766244079799</Y>
                        <Z units="km">-3364.7243478568598</Z>
                        <X_DOT units="km/s">0.91811657809337999</X_DOT>
                        <Y_DOT units="km/s">5.9968237231876396</Y_DOT>
                        <Z_DOT units="km/s">-4.6679645859597398</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-359T02:15:28.908Z</EPOCH>
                        <X units="km">-3602.9715863838001</X>
                        <Y units="km">-2176.0853518000299</Y>
                        <Z units="km">5329.13118178083</Z>
                        <X_DOT units="km/s">3.76399282458586</X_DOT>
                        <Y_DOT units="km/s">-6.6702728186129701</Y_DOT>
                        <Z_DOT units="km/s">-0.17501237667346001</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-359T03:15:28.908Z</EPOCH>
                        <X units="km">-432.14607193099999</X>
                        <Y units="km">6020.3274223786502</Y>
                        <Z units="km">-3123.17487227639</Z>
                        <X_DOT units="km/s">-5.5054367069027998</X_DOT>
                        <Y_DOT units="km/s">2.1329900718223298</Y_DOT>
                        <Z_DOT units="km/s">4.8797483945317799</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-359T04:15:28.908Z</EPOCH>
                        <X units="km">4135.1476960835198</X>
                        <Y units="km">-5170.0284484351996</Y>
                        <Z units="km">-1552.4606711409499</Z>
                        <X_DOT units="km/s">2.9592191688247498</X_DOT>
                        <Y_DOT units="km/s">4.09264080028459</Y_DOT>
                        <Z_DOT units="km/s">-5.7554130180361396</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-359T05:15:28.908Z</EPOCH>
                        <X units="km">-4594.29992317498</X>
                        <Y units="km">269.088117410488</Y>
                        <Z units="km">4993.0780534310597</Z>
                        <X_DOT units="km/s">1.8754341423935199</X_DOT>
                        <Y_DOT units="km/s">-7.1235990172314798</Y_DOT>
                        <Z_DOT units="km/s">2.1092744747035699</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-359T06:15:28.908Z</EPOCH>
                        <X units="km">1497.4643178577701</X>
                        <Y units="km">4845.0766556097897</Y>
                        <Z units="km">-4525.5040817198596</Z>
                        <X_DOT units="km/s">-5.2318455405989202</X_DOT>
                        <Y_DOT units="km/s">4.5913247637024597</Y_DOT>
                        <Z_DOT units="km/s">3.1882339400747401</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-359T07:15:28.908Z</EPOCH>
                        <X units="km">2769.4968888204198</X>
                        <Y units="km">-6189.74702378048</Y>
                        <Z units="km">489.72020437130197</Z>
                        <X_DOT units="km/s">4.5163185951093299</X_DOT>
                        <Y_DOT units="km/s">1.54152566649343</Y_DOT>
                        <Z_DOT units="km/s">-5.9903465622449596</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-359T08:15:28.908Z</EPOCH>
                        <X units="km">-4852.8826083229396</X>
                        <Y units="km">2689.8673038322299</Y>
                        <Z units="km">3915.8377636027999</Z>
                        <X_DOT units="km/s">-0.29168284731411998</X_DOT>
                        <Y_DOT units="km/s">-6.4787534830012898</Y_DOT>
                        <Z_DOT units="km/s">4.0835466022512898</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-359T09:15:28.908Z</EPOCH>
                        <X units="km">3172.5047520625499</X>
                        <Y units="km">2914.44382019978</Y>
                        <Z units="km">-5258.8052099038096</Z>
                        <X_DOT units="km/s">-4.1398431465899899</X_DOT>
                        <Y_DOT units="km/s">6.3542792718645398</Y_DOT>
                        <Z_DOT units="km/s">1.0273740237768401</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-359T10:15:28.908Z</EPOCH>
                        <X units="km">981.53641059545703</X>
                        <Y units="km">-6259.0903075399901</Y>
                        <Z units="km">2459.9266821114502</Z>
                        <X_DOT units="km/s">5.3469793312243397</X_DOT>
                        <Y_DOT units="km/s">-1.2664513529961601</Y_DOT>
                        <Z_DOT units="km/s">-5.3370588145752498</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-359T11:15:28.908Z</EPOCH>
                        <X units="km">-4343.1995072806603</X>
                        <Y units="km">4709.6814940254999</Y>
                        <Z units="km">2257.0954335162201</Z>
                        <X_DOT units="km/s">-2.3916135911804002</X_DOT>
                        <Y_DOT units="km/s">-4.8256490340011302</Y_DOT>
                        <Z_DOT units="km/s">5.4534677834681196</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-359T12:15:28.908Z</EPOCH>
                        <X units="km">4331.1659976568099</X>
                        <Y units="km">523.16519820046699</Y>
                        <Z units="km">-5214.5556324037898</Z>
                        <X_DOT units="km/s">-2.4116598751990201</X_DOT>
                        <Y_DOT units="km/s">7.1482818354609297</Y_DOT>
                        <Z_DOT units="km/s">-1.2826596435412001</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-359T13:15:28.908Z</EPOCH>
                        <X units="km">-941.06000956400999</X>
                        <Y units="km">-5361.8236056963497</Y>
                        <Z units="km">4064.8727718253999</Z>
                        <X_DOT units="km/s">5.3259887715883796</X_DOT>
                        <Y_DOT units="km/s">-3.8943795553748699</Y_DOT>
                        <Z_DOT units="km/s">-3.8922871896403302</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-359T14:15:28.908Z</EPOCH>
                        <X units="km">-3154.1864196278898</X>
                        <Y units="km">6011.71155374109</Y>
                        <Z units="km">263.66166032848901</Z>
                        <X_DOT units="km/s">-4.0923136827797899</X_DOT>
                        <Y_DOT units="km/s">-2.4157513187249502</Y_DOT>
                        <Z_DOT units="km/s">6.0131335104675996</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-359T15:15:28.908Z</EPOCH>
                        <X units="km">4798.4010889587698</X>
                        <Y units="km">-1962.8437002707101</Y>
                        <Z units="km">-4399.8066365693503</Z>
                        <X_DOT units="km/s">-0.32266790490213998</X_DOT>
                        <Y_DOT units="km/s">6.8472153477235498</Y_DOT>
                        <Z_DOT units="km/s">-3.40368292996583</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-359T16:15:28.908Z</EPOCH>
                        <X units="km">-2695.2897392223699</X>
                        <Y units="km">-3632.1441699982902</Y>
                        <Z units="km">5066.8407491778999</Z>
                        <X_DOT units="km/s">4.4669338732675499</X_DOT>
                        <Y_DOT units="km/s">-5.9352977268001199</Y_DOT>
                        <Z_DOT units="km/s">-1.87147549375719</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-359T17:15:28.908Z</EPOCH>
                        <X units="km">-1478.67041001044</X>
                        <Y units="km">6391.9322378011302</Y>
                        <Z units="km">-1769.8755455002799</Z>
                        <X_DOT units="km/s">-5.1293603548817801</X_DOT>
                        <Y_DOT units="km/s">0.38195113525781998</Y_DOT>
                        <Z_DOT units="km/s">5.6790287582141001</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-359T18:15:28.908Z</EPOCH>
                        <X units="km">4506.7619014157899</X>
                        <Y units="km">-4161.5241944837699</Y>
                        <Z units="km">-2934.9267591370599</Z>
                        <X_DOT units="km/s">1.7976967707939799</X_DOT>
                        <Y_DOT units="km/s">5.4895320806764101</Y_DOT>
                        <Z_DOT units="km/s">-5.0235401625504696</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-359T19:15:28.908Z</EPOCH>
                        <X units="km">-4006.9117993577802</X>
                        <Y units="km">-1331.9666466772001</Y>
                        <Z units="km">5317.9381998890103</Z>
                        <X_DOT units="km/s">2.9132216866326299</X_DOT>
                        <Y_DOT units="km/s">-7.0733051423109599</Y_DOT>
                        <Z_DOT units="km/s">0.42622660878289997</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-359T20:16:00.000Z</EPOCH>
                        <X units="km">246.464130451122</X>
                        <Y units="km">5880.7593616449603</Y>
                        <Z units="km">-3398.0093637456998</Z>
                        <X_DOT units="km/s">-5.3577528814168396</X_DOT>
                        <Y_DOT units="km/s">2.9020703330590099</Y_DOT>
                        <Z_DOT units="km/s">4.6401766951657004</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-359T21:16:00.000Z</EPOCH>
                        <X units="km">3618.45307151934</X>
                        <Y units="km">-5626.9869119280302</Y>
                        <Z units="km">-1217.7791645897701</Z>
                        <X_DOT units="km/s">3.4760511688882199</X_DOT>
                        <Y_DOT units="km/s">3.4995619050825701</Y_DOT>
                        <Z_DOT units="km/s">-5.8569144457790001</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-359T22:16:00.000Z</EPOCH>
                        <X units="km">-4642.2004749482003</X>
                        <Y units="km">965.72609693704601</Y>
                        <Z units="km">4860.5715311029699</Z>
                        <X_DOT units="km/s">1.0979877837721399</X_DOT>
                        <Y_DOT units="km/s">-7.16954727397267</Y_DOT>
                        <Z_DOT units="km/s">2.4720768414233998</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-359T23:16:00.000Z</EPOCH>
                        <X units="km">2072.7346587083898</X>
                        <Y units="km">4450.9095401566401</Y>
                        <Z units="km">-4700.5352826518201</Z>
                        <X_DOT units="km/s">-4.7993716963580999</X_DOT>
                        <Y_DOT units="km/s">5.2396703363055304</Y_DOT>
                        <Z_DOT units="km/s">2.8492286025741902</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-360T00:16:00.000Z</EPOCH>
                        <X units="km">2115.3683451021798</X>
                        <Y units="km">-6407.0190308391902</Y>
                        <Z units="km">834.32924235716303</Z>
                        <X_DOT units="km/s">4.7668231195733597</X_DOT>
                        <Y_DOT units="km/s">0.79418919871640004</Y_DOT>
                        <Z_DOT units="km/s">-5.9419090387084603</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-360T01:16:00.000Z</EPOCH>
                        <X units="km">-4629.2490611269895</X>
                        <Y units="km">3347.1611807889399</Y>
                        <Z units="km">3672.0144764850602</Z>
                        <X_DOT units="km/s">-1.0285826802323501</X_DOT>
                        <Y_DOT units="km/s">-6.2165688197894902</Y_DOT>
                        <Z_DOT units="km/s">4.3636382974975296</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-360T02:16:00.000Z</EPOCH>
                        <X units="km">3553.2172002797802</X>
                        <Y units="km">2328.3312538502701</Y>
                        <Z units="km">-5307.4196381185502</Z>
                        <X_DOT units="km/s">-3.4918274803503602</X_DOT>
                        <Y_DOT units="km/s">6.7796613404579604</Y_DOT>
                        <Z_DOT units="km/s">0.64036763888852999</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-360T03:16:00.000Z</EPOCH>
                        <X units="km">293.92929442821298</X>
                        <Y units="km">-6202.7307287036301</Y>
                        <Z units="km">2762.1406591957998</Z>
                        <X_DOT units="km/s">5.2915213397592504</X_DOT>
                        <Y_DOT units="km/s">-2.0487059840445601</Y_DOT>
                        <Z_DOT units="km/s">-5.1455409879713896</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-360T04:16:00.000Z</EPOCH>
                        <X units="km">-3884.2517616650198</X>
                        <Y units="km">5223.9294854018599</Y>
                        <Z units="km">1938.7205959923599</Z>
                        <X_DOT units="km/s">-2.97243926344898</X_DOT>
                        <Y_DOT units="km/s">-4.2973092039686804</Y_DOT>
                        <Z_DOT units="km/s">5.6084302783478899</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-360T05:16:00.000Z</EPOCH>
                        <X units="km">4459.3675174684304</X>
                        <Y units="km">-162.80892703266801</Y>
                        <Z units="km">-5129.9019003625499</Z>
                        <X_DOT units="km/s">-1.64901883049078</X_DOT>
                        <Y_DOT units="km/s">7.2855800934914603</Y_DOT>
                        <Z_DOT units="km/s">-1.6607121425254301</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-360T06:16:00.000Z</EPOCH>
                        <X units="km">-1555.8459521693601</X>
                        <Y units="km">-5041.5749062610403</Y>
                        <Z units="km">4279.9251745587799</Z>
                        <X_DOT units="km/s">4.9745596564568704</X_DOT>
                        <Y_DOT units="km/s">-4.5897696825552297</Y_DOT>
                        <Z_DOT units="km/s">-3.5867817689455999</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-360T07:16:00.000Z</EPOCH>
                        <X units="km">-2530.6757402118701</X>
                        <Y units="km">6304.5506178031501</Y>
                        <Z units="km">-83.240851584901904</Z>
                        <X_DOT units="km/s">-4.4275472652960604</X_DOT>
                        <Y_DOT units="km/s">-1.7024571586194399</Y_DOT>
                        <Z_DOT units="km/s">6.0199289859346301</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-360T08:16:00.000Z</EPOCH>
                        <X units="km">4654.0342436158198</X>
                        <Y units="km">-2642.8990459095799</Y>
                        <Z units="km">-4194.7978535913398</Z>
                        <X_DOT units="km/s">0.43715913595512002</X_DOT>
                        <Y_DOT units="km/s">6.6751331933063698</Y_DOT>
                        <Z_DOT units="km/s">-3.7179947572635399</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-360T09:16:00.000Z</EPOCH>
                        <X units="km">-3142.27371384052</X>
                        <Y units="km">-3095.8857940377802</Y>
                        <Z units="km">5163.8059592420004</Z>
                        <X_DOT units="km/s">3.87367498415525</X_DOT>
                        <Y_DOT units="km/s">-6.4378772024962201</Y_DOT>
                        <Z_DOT units="km/s">-1.4961150598603301</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-360T10:16:00.000Z</EPOCH>
                        <X units="km">-788.66559078649698</X>
                        <Y units="km">6416.8531919315201</Y>
                        <Z units="km">-2093.4143584957901</Z>
                        <X_DOT units="km/s">-5.1647185083148202</X_DOT>
                        <Y_DOT units="km/s">1.16778328097163</Y_DOT>
                        <Z_DOT units="km/s">5.53708226810756</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-360T11:16:00.000Z</EPOCH>
                        <X units="km">4111.6692030884096</X>
                        <Y units="km">-4729.6353436367999</Y>
                        <Z units="km">-2639.3975993947602</Z>
                        <X_DOT units="km/s">2.4358603695977199</X_DOT>
                        <Y_DOT units="km/s">5.0342184655804596</Y_DOT>
                        <Z_DOT units="km/s">-5.2281318455553301</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-360T12:16:00.000Z</EPOCH>
                        <X units="km">-4214.57271661101</X>
                        <Y units="km">-664.33481546278995</Y>
                        <Z units="km">5282.3997630881304</Z>
                        <X_DOT units="km/s">2.1709177040904901</X_DOT>
                        <Y_DOT units="km/s">-7.3024214275280004</Y_DOT>
                        <Z_DOT units="km/s">0.81561457780502999</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-360T13:16:00.000Z</EPOCH>
                        <X units="km">1060.2355260853101</X>
                        <Y units="km">5539.8610506190598</Y>
                        <Z units="km">-3792.0250784796599</Z>
                        <X_DOT units="km/s">-5.0758365226156199</X_DOT>
                        <Y_DOT units="km/s">3.86642134610149</Y_DOT>
                        <Z_DOT units="km/s">4.2344798997771402</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-360T14:16:00.000Z</EPOCH>
                        <X units="km">2925.0812941670301</X>
                        <Y units="km">-6098.8947115716801</Y>
                        <Z units="km">-693.53534062865299</Z>
                        <X_DOT units="km/s">4.0318852351758903</X_DOT>
                        <Y_DOT units="km/s">2.6081779446049902</Y_DOT>
                        <Z_DOT units="km/s">-5.9653460099710003</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-360T15:16:00.000Z</EPOCH>
                        <X units="km">-4609.3737651785004</X>
                        <Y units="km">1880.55835772161</Y>
                        <Z units="km">4617.9759377871596</Z>
                        <X_DOT units="km/s">0.1403456367898</X_DOT>
                        <Y_DOT units="km/s">-7.0471671224840797</Y_DOT>
                        <Z_DOT units="km/s">3.0074327109892498</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-360T16:16:00.000Z</EPOCH>
                        <X units="km">2724.5242578874499</X>
                        <Y units="km">3805.93244271716</Y>
                        <Z units="km">-4929.4287875824402</Z>
                        <X_DOT units="km/s">-4.18527884240806</X_DOT>
                        <Y_DOT units="km/s">5.9792007748475999</Y_DOT>
                        <Z_DOT units="km/s">2.3073067713628999</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-360T17:16:00.000Z</EPOCH>
                        <X units="km">1286.4976732929099</X>
                        <Y units="km">-6536.1341027831004</Y>
                        <Z units="km">1354.9115615312701</Z>
                        <X_DOT units="km/s">4.9753173832460904</X_DOT>
                        <Y_DOT units="km/s">-0.23354553464509001</Y_DOT>
                        <Z_DOT units="km/s">-5.8187453490003298</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-360T18:16:00.000Z</EPOCH>
                        <X units="km">-4269.2558530349197</X>
                        <Y units="km">4148.7025975874403</Y>
                        <Z units="km">3268.1246991807102</Z>
                        <X_DOT units="km/s">-1.8961246791312101</X_DOT>
                        <Y_DOT units="km/s">-5.7042942868634299</Y_DOT>
                        <Z_DOT units="km/s">4.7559190736710004</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-360T19:16:00.000Z</EPOCH>
                        <X units="km">3942.1081933728201</X>
                        <Y units="km">1479.82075390715</Y>
                        <Z units="km">-5337.86671919943</Z>
                        <X_DOT units="km/s">-2.6431608109981202</X_DOT>
                        <Y_DOT units="km/s">7.1811168320773504</Y_DOT>
                        <Z_DOT units="km/s">0.042682717918969999</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-360T20:16:00.000Z</EPOCH>
                        <X units="km">-541.143231267185</X>
                        <Y units="km">-5969.1266253748599</Y>
                        <Z units="km">3202.6036170052098</Z>
                        <X_DOT units="km/s">5.1210664655914098</X_DOT>
                        <Y_DOT units="km/s">-3.05332133914531</Y_DOT>
                        <Z_DOT units="km/s">-4.8091507173895804</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-360T21:16:00.000Z</EPOCH>
                        <X units="km">-3253.70417550001</X>
                        <Y units="km">5788.0031986280301</Y>
                        <Z units="km">1432.60022778383</Z>
                        <X_DOT units="km/s">-3.6144452867494499</X_DOT>
                        <Y_DOT units="km/s">-3.4728773974718901</Y_DOT>
                        <Z_DOT units="km/s">5.79924372381209</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-360T22:16:00.000Z</EPOCH>
                        <X units="km">4525.3166998103598</X>
                        <Y units="km">-1085.59898515854</Y>
                        <Z units="km">-4957.71757788797</Z>
                        <X_DOT units="km/s">-0.69716912152651001</X_DOT>
                        <Y_DOT units="km/s">7.28716862495983</Y_DOT>
                        <Z_DOT units="km/s">-2.2282241582371398</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-360T23:16:00.000Z</EPOCH>
                        <X units="km">-2266.1525730732301</X>
                        <Y units="km">-4480.0998196669498</Y>
                        <Z units="km">4575.8677222739598</Z>
                        <X_DOT units="km/s">4.4522058599466998</X_DOT>
                        <Y_DOT units="km/s">-5.4157533932544801</Y_DOT>
                        <Z_DOT units="km/s">-3.0869415824927202</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-361T00:16:00.000Z</EPOCH>
                        <X units="km">-1729.3300656618301</X>
                        <Y units="km">6541.4678199353002</Y>
                        <Z units="km">-615.91322216475805</Z>
                        <X_DOT units="km/s">-4.7416239042525401</X_DOT>
                        <Y_DOT units="km/s">-0.69501345485758004</Y_DOT>
                        <Z_DOT units="km/s">5.9808867206395098</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-361T01:16:00.000Z</EPOCH>
                        <X units="km">4386.67722478214</X>
                        <Y units="km">-3495.224625197</Y>
                        <Z units="km">-3845.3562758079902</Z>
                        <X_DOT units="km/s">1.34181048813819</X_DOT>
                        <Y_DOT units="km/s">6.2753025606320403</Y_DOT>
                        <Z_DOT units="km/s">-4.1708420048365404</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-361T02:16:00.000Z</EPOCH>
                        <X units="km">-3615.0881734775198</X>
                        <Y units="km">-2295.3944277618398</Y>
                        <Z units="km">5270.5668690647299</Z>
                        <X_DOT units="km/s">3.0830812762230799</X_DOT>
                        <Y_DOT units="km/s">-6.9543021991511598</Y_DOT>
                        <Z_DOT units="km/s">-0.90814551604270999</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-361T03:16:00.000Z</EPOCH>
                        <X units="km">55.877813186293302</X>
                        <Y units="km">6289.54390799258</Y>
                        <Z units="km">-2572.3756772438601</Z>
                        <X_DOT units="km/s">-5.1028161664369698</X_DOT>
                        <Y_DOT units="km/s">2.19852618366235</Y_DOT>
                        <Z_DOT units="km/s">5.2743686517921402</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-361T04:16:00.000Z</EPOCH>
                        <X units="km">3554.4092678804</X>
                        <Y units="km">-5378.3836687905696</Y>
                        <Z units="km">-2164.7044612551699</Z>
                        <X_DOT units="km/s">3.1520720946110798</X_DOT>
                        <Y_DOT units="km/s">4.2946634388722904</Y_DOT>
                        <Z_DOT units="km/s">-5.4984497800455099</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-361T05:16:00.000Z</EPOCH>
                        <X units="km">-4377.8322272594596</X>
                        <Y units="km">250.702915093792</Y>
                        <Z units="km">5184.2733699944602</Z>
                        <X_DOT units="km/s">1.2365253745740601</X_DOT>
                        <Y_DOT units="km/s">-7.4303064738272599</Y_DOT>
                        <Z_DOT units="km/s">1.40488330018459</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-361T06:16:00.000Z</EPOCH>
                        <X units="km">1817.0957795198001</X>
                        <Y units="km">5068.9526018687702</Y>
                        <Z units="km">-4147.2451266902999</Z>
                        <X_DOT units="km/s">-4.6495052327389397</X_DOT>
                        <Y_DOT units="km/s">4.7612199438841101</Y_DOT>
                        <Z_DOT units="km/s">3.7873472729638</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-361T07:16:00.000Z</EPOCH>
                        <X units="km">2164.4671525783701</X>
                        <Y units="km">-6443.64877966515</Y>
                        <Z units="km">-163.46731110416701</Z>
                        <X_DOT units="km/s">4.4485481687237396</X_DOT>
                        <Y_DOT units="km/s">1.64221741346401</Y_DOT>
                        <Z_DOT units="km/s">-6.0132810565662398</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-361T08:16:00.000Z</EPOCH>
                        <X units="km">-4437.4800559838504</X>
                        <Y units="km">2771.0965237155301</Y>
                        <Z units="km">4328.7626053357199</Z>
                        <X_DOT units="km/s">-0.79401996104870998</X_DOT>
                        <Y_DOT units="km/s">-6.7650396462111102</Y_DOT>
                        <Z_DOT units="km/s">3.5128473010831098</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-361T09:16:00.000Z</EPOCH>
                        <X units="km">3274.6308203482199</X>
                        <Y units="km">3064.0283003971299</Y>
                        <Z units="km">-5108.9915134780604</Z>
                        <X_DOT units="km/s">-3.4620974874488</X_DOT>
                        <Y_DOT units="km/s">6.5995116736332999</Y_DOT>
                        <Z_DOT units="km/s">1.7427164128602399</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-361T10:16:00.000Z</EPOCH>
                        <X units="km">441.70446661249201</X>
                        <Y units="km">-6522.1024392245599</Y>
                        <Z units="km">1862.53690157199</Z>
                        <X_DOT units="km/s">5.02635109337161</X_DOT>
                        <Y_DOT units="km/s">-1.2766000658444201</Y_DOT>
                        <Z_DOT units="km/s">-5.63731771125964</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-361T11:16:00.000Z</EPOCH>
                        <X units="km">-3788.9044649525399</X>
                        <Y units="km">4873.7576755303198</Y>
                        <Z units="km">2831.3301426214498</Z>
                        <X_DOT units="km/s">-2.6812405657846798</X_DOT>
                        <Y_DOT units="km/s">-5.0540715427238698</Y_DOT>
                        <Z_DOT units="km/s">5.1010060639230801</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-361T12:16:00.000Z</EPOCH>
                        <X units="km">4199.1855706179103</X>
                        <Y units="km">581.86676149814605</Y>
                        <Z units="km">-5315.3851719731401</Z>
                        <X_DOT units="km/s">-1.7379578318828599</X_DOT>
                        <Y_DOT units="km/s">7.4313344591465302</Y_DOT>
                        <Z_DOT units="km/s">-0.55581645007526004</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-361T13:16:00.000Z</EPOCH>
                        <X units="km">-1335.6811008622201</X>
                        <Y units="km">-5598.1548679069801</Y>
                        <Z units="km">3611.7598849192</Z>
                        <X_DOT units="km/s">4.79830771573537</X_DOT>
                        <Y_DOT units="km/s">-4.0092557309381398</Y_DOT>
                        <Z_DOT units="km/s">-4.4253153676022903</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-361T14:16:00.000Z</EPOCH>
                        <X units="km">-2541.8505350021501</X>
                        <Y units="km">6233.0577749303002</Y>
                        <Z units="km">913.71892181648298</Z>
                        <X_DOT units="km/s">-4.1258192574280601</X_DOT>
                        <Y_DOT units="km/s">-2.5574137834821</Y_DOT>
                        <Z_DOT units="km/s">5.9321574811214504</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-361T15:16:00.000Z</EPOCH>
                        <X units="km">4450.3044075514999</X>
                        <Y units="km">-1999.08576484132</Y>
                        <Z units="km">-4736.8779383840601</Z>
                        <X_DOT units="km/s">0.24768066073794001</X_DOT>
                        <Y_DOT units="km/s">7.1281597297621602</Y_DOT>
                        <Z_DOT units="km/s">-2.7722192965958601</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-361T16:16:00.000Z</EPOCH>
                        <X units="km">-2885.89053259811</X>
                        <Y units="km">-3810.6236328973901</Y>
                        <Z units="km">4825.4589996165496</Z>
                        <X_DOT units="km/s">3.8083185345888699</X_DOT>
                        <Y_DOT units="km/s">-6.1351316797799802</Y_DOT>
                        <Z_DOT units="km/s">-2.5580347863072999</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-361T17:16:00.000Z</EPOCH>
                        <X units="km">-898.13092143254005</X>
                        <Y units="km">6637.71711933196</Y>
                        <Z units="km">-1140.5254008801101</Z>
                        <X_DOT units="km/s">-4.8999919806143204</X_DOT>
                        <Y_DOT units="km/s">0.34308414366545997</Y_DOT>
                        <Z_DOT units="km/s">5.8819775012064603</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-361T18:16:00.000Z</EPOCH>
                        <X units="km">3992.4135988425401</X>
                        <Y units="km">-4282.9628572840902</Y>
                        <Z units="km">-3459.11378827003</Z>
                        <X_DOT units="km/s">2.1793493446837799</X_DOT>
                        <Y_DOT units="km/s">5.73178073455981</Y_DOT>
                        <Z_DOT units="km/s">-4.5804513504183602</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-361T19:16:00.000Z</EPOCH>
                        <X units="km">-3964.0193227816299</X>
                        <Y units="km">-1431.40284535568</Y>
                        <Z units="km">5324.2783828367701</Z>
                        <X_DOT units="km/s">2.21947000863402</X_DOT>
                        <Y_DOT units="km/s">-7.3263653261471298</Y_DOT>
                        <Z_DOT units="km/s">-0.31251825151717</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-361T20:16:00.000Z</EPOCH>
                        <X units="km">876.19835105685104</X>
                        <Y units="km">6022.1894858874803</Y>
                        <Z units="km">-3025.0948366798598</Z>
                        <X_DOT units="km/s">-4.8848181052805204</X_DOT>
                        <Y_DOT units="km/s">3.1973421163275599</Y_DOT>
                        <Z_DOT units="km/s">4.9587228195501503</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-361T21:16:00.000Z</EPOCH>
                        <X units="km">2902.00481958101</X>
                        <Y units="km">-5919.4190206726298</Y>
                        <Z units="km">-1668.9104985063</Z>
                        <X_DOT units="km/s">3.75235749494</X_DOT>
                        <Y_DOT units="km/s">3.4480511008233101</Y_DOT>
                        <Z_DOT units="km/s">-5.7140062419775299</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-361T22:16:00.000Z</EPOCH>
                        <X units="km">-4401.2886274566099</X>
                        <Y units="km">1177.14085871828</Y>
                        <Z units="km">5034.2795939889302</Z>
                        <X_DOT units="km/s">0.28749486155352999</X_DOT>
                        <Y_DOT units="km/s">-7.3968698397559098</Y_DOT>
                        <Z_DOT units="km/s">1.9811314800623501</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-361T23:16:00.000Z</EPOCH>
                        <X units="km">2497.2487087817599</X>
                        <Y units="km">4478.6616888847602</Y>
                        <Z units="km">-4461.5842144152202</Z>
                        <X_DOT units="km/s">-4.0901079295243399</X_DOT>
                        <Y_DOT units="km/s">5.5657689419952998</Y_DOT>
                        <Z_DOT units="km/s">3.30285598379524</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-362T00:16:00.000Z</EPOCH>
                        <X units="km">1357.2035969116901</X>
                        <Y units="km">-6652.1790482644401</Y>
                        <Z units="km">368.07761114873603</Z>
                        <X_DOT units="km/s">4.7155554448186603</X_DOT>
                        <Y_DOT units="km/s">0.62451642160951004</Y_DOT>
                        <Z_DOT units="km/s">-6.0020476860962901</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-362T01:16:00.000Z</EPOCH>
                        <X units="km">-4131.8957601125803</X>
                        <Y units="km">3613.0022837470501</Y>
                        <Z units="km">3997.6285814257799</Z>
                        <X_DOT units="km/s">-1.6772119550039699</X_DOT>
                        <Y_DOT units="km/s">-6.3303282932183897</Y_DOT>
                        <Z_DOT units="km/s">3.9827138602166601</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-362T02:16:00.000Z</EPOCH>
                        <X units="km">3707.5247678609699</X>
                        <Y units="km">2243.91853040044</Y>
                        <Z units="km">-5237.7253508188996</Z>
                        <X_DOT units="km/s">-2.6517002214412302</X_DOT>
                        <Y_DOT units="km/s">7.0842873792323999</Y_DOT>
                        <Z_DOT units="km/s">1.16236629059288</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-362T03:16:00.000Z</EPOCH>
                        <X units="km">-392.30944270203503</X>
                        <Y units="km">-6365.7161429437201</Y>
                        <Z units="km">2349.8971393493298</Z>
                        <X_DOT units="km/s">4.91874028154594</X_DOT>
                        <Y_DOT units="km/s">-2.3048178000113602</Y_DOT>
                        <Z_DOT units="km/s">-5.4003885128236</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-362T04:16:00.000Z</EPOCH>
                        <X units="km">-3203.8842508984399</X>
                        <Y units="km">5500.1733226468004</Y>
                        <Z units="km">2368.2447370165801</Z>
                        <X_DOT units="km/s">-3.3607247241835001</X_DOT>
                        <Y_DOT units="km/s">-4.2858727334487696</Y_DOT>
                        <Z_DOT units="km/s">5.3943757152131004</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-362T05:16:00.000Z</EPOCH>
                        <X units="km">4319.1008742778504</X>
                        <Y units="km">-340.79903326801502</Y>
                        <Z units="km">-5240.1660120596498</Z>
                        <X_DOT units="km/s">-0.80307754423537003</X_DOT>
                        <Y_DOT units="km/s">7.5226237910699201</Y_DOT>
                        <Z_DOT units="km/s">-1.14696969233321</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-362T06:16:00.000Z</EPOCH>
                        <X units="km">-2067.32807520388</X>
                        <Y units="km">-5101.0636795200498</Y>
                        <Z units="km">3983.3579295077802</Z>
                        <X_DOT units="km/s">4.3343042229359403</X_DOT>
                        <Y_DOT units="km/s">-4.88927368546645</Y_DOT>
                        <Z_DOT units="km/s">-3.9984371492880402</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-362T07:16:00.000Z</EPOCH>
                        <X units="km">-1767.89477817434</X>
                        <Y units="km">6548.0172296888304</Y>
                        <Z units="km">386.01137808345902</Z>
                        <X_DOT units="km/s">-4.4956191779127002</X_DOT>
                        <Y_DOT units="km/s">-1.5729154295282699</Y_DOT>
                        <Z_DOT units="km/s">6.0054352110330198</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-362T08:16:00.000Z</EPOCH>
                        <X units="km">4238.1432961991204</X>
                        <Y units="km">-2882.1988849592499</Y>
                        <Z units="km">-4469.32969964936</Z>
                        <X_DOT units="km/s">1.1617649619217501</X_DOT>
                        <Y_DOT units="km/s">6.8116373406270601</Y_DOT>
                        <Z_DOT units="km/s">-3.28812888453681</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-362T09:16:00.000Z</EPOCH>
                        <X units="km">-3400.3648238302399</X>
                        <Y units="km">-3048.2156892635799</Y>
                        <Z units="km">5027.0527284612099</Z>
                        <X_DOT units="km/s">3.060104412406</X_DOT>
                        <Y_DOT units="km/s">-6.7314399270765897</Y_DOT>
                        <Z_DOT units="km/s">-2.0038808558772998</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-362T10:16:00.000Z</EPOCH>
                        <X units="km">-58.394583765991896</X>
                        <Y units="km">6590.6846533193902</Y>
                        <Z units="km">-1653.34491722793</Z>
                        <X_DOT units="km/s">-4.9003751709621604</X_DOT>
                        <Y_DOT units="km/s">1.38827124908858</Y_DOT>
                        <Z_DOT units="km/s">5.7245242432314001</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-362T11:16:00.000Z</EPOCH>
                        <X units="km">3481.35734415959</X>
                        <Y units="km">-4989.5372801721796</Y>
                        <Z units="km">-3038.2831399340998</Z>
                        <X_DOT units="km/s">2.9293896133863799</X_DOT>
                        <Y_DOT units="km/s">5.05517710396047</Y_DOT>
                        <Z_DOT units="km/s">-4.9456512330251403</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-362T12:16:00.000Z</EPOCH>
                        <X units="km">-4179.4054815291001</X>
                        <Y units="km">-523.332744890855</Y>
                        <Z units="km">5325.7521195003101</Z>
                        <X_DOT units="km/s">1.3056202987974199</X_DOT>
                        <Y_DOT units="km/s">-7.5444184582174803</Y_DOT>
                        <Z_DOT units="km/s">0.28651708346973997</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-362T13:16:00.000Z</EPOCH>
                        <X units="km">1648.5410866959301</X>
                        <Y units="km">5620.6865065558204</Y>
                        <Z units="km">-3446.79314215043</Z>
                        <X_DOT units="km/s">-4.5175669517821104</X_DOT>
                        <Y_DOT units="km/s">4.1389403792071597</Y_DOT>
                        <Z_DOT units="km/s">4.5954368581213103</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-362T14:16:00.000Z</EPOCH>
                        <X units="km">2173.7875382437801</X>
                        <Y units="km">-6338.3625313681996</Y>
                        <Z units="km">-1157.9868612839</Z>
                        <X_DOT units="km/s">4.2194884200904204</X_DOT>
                        <Y_DOT units="km/s">2.5167216620066601</Y_DOT>
                        <Z_DOT units="km/s">-5.8730690329371704</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-362T15:16:00.000Z</EPOCH>
                        <X units="km">-4284.90200701105</X>
                        <Y units="km">2088.1936396649098</Y>
                        <Z units="km">4835.23228312011</Z>
                        <X_DOT units="km/s">-0.64755312630844997</X_DOT>
                        <Y_DOT units="km/s">-7.2028383522043704</Y_DOT>
                        <Z_DOT units="km/s">2.5356138793687601</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-362T16:16:00.000Z</EPOCH>
                        <X units="km">3081.900652236</X>
                        <Y units="km">3785.7691440507601</Y>
                        <Z units="km">-4730.3862618711801</Z>
                        <X_DOT units="km/s">-3.4151226374125399</X_DOT>
                        <Y_DOT units="km/s">6.2579249474393501</Y_DOT>
                        <Z_DOT units="km/s">2.7881792915319101</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-362T17:16:00.000Z</EPOCH>
                        <X units="km">526.41115218881805</X>
                        <Y units="km">-6719.01852805006</Y>
                        <Z units="km">893.26989570300896</Z>
                        <X_DOT units="km/s">4.8273158807030097</X_DOT>
                        <Y_DOT units="km/s">-0.41677263803235998</Y_DOT>
                        <Z_DOT units="km/s">-5.9314989372559799</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-362T18:16:00.000Z</EPOCH>
                        <X units="km">-3702.73277973724</X>
                        <Y units="km">4386.1057315256603</Y>
                        <Z units="km">3627.8631846286298</Z>
                        <X_DOT units="km/s">-2.4874871059966801</X_DOT>
                        <Y_DOT units="km/s">-5.7541111412509798</Y_DOT>
                        <Z_DOT units="km/s">4.4111132482218096</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-362T19:16:00.000Z</EPOCH>
                        <X units="km">4013.9830840773898</X>
                        <Y units="km">1367.33741545518</Y>
                        <Z units="km">-5314.3059539702899</Z>
                        <X_DOT units="km/s">-1.77563947692096</X_DOT>
                        <Y_DOT units="km/s">7.4212978141073904</Y_DOT>
                        <Z_DOT units="km/s">0.57262133330833997</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-362T20:16:00.000Z</EPOCH>
                        <X units="km">-1196.55451097529</X>
                        <Y units="km">-6069.9306951386798</Y>
                        <Z units="km">2812.8971772363798</Z>
                        <X_DOT units="km/s">4.6579395569748598</X_DOT>
                        <Y_DOT units="km/s">-3.2955230853362498</Y_DOT>
                        <Z_DOT units="km/s">-5.1104929420071699</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-362T21:16:00.000Z</EPOCH>
                        <X units="km">-2528.6566353205899</X>
                        <Y units="km">6016.3025498583302</Y>
                        <Z units="km">1881.3957885887301</Z>
                        <X_DOT units="km/s">-3.9195161308008601</X_DOT>
                        <Y_DOT units="km/s">-3.41478807946539</Y_DOT>
                        <Z_DOT units="km/s">5.6338799468718896</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-362T22:16:00.000Z</EPOCH>
                        <X units="km">4299.0845679960703</X>
                        <Y units="km">-1266.89222391928</Y>
                        <Z units="km">-5113.7158390609202</Z>
                        <X_DOT units="km/s">0.13781419023611999</X_DOT>
                        <Y_DOT units="km/s">7.4529527787042902</Y_DOT>
                        <Z_DOT units="km/s">-1.7264350317017001</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-362T23:16:00.000Z</EPOCH>
                        <X units="km">-2717.6065226529299</X>
                        <Y units="km">-4487.9084386991299</Y>
                        <Z units="km">4315.58595360243</Z>
                        <X_DOT units="km/s">3.7419505343940802</X_DOT>
                        <Y_DOT units="km/s">-5.6746669069802804</Y_DOT>
                        <Z_DOT units="km/s">-3.5325116378962398</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-363T00:16:00.000Z</EPOCH>
                        <X units="km">-954.31776463837002</X>
                        <Y units="km">6724.6344870489102</Y>
                        <Z units="km">-144.47052128305</Z>
                        <X_DOT units="km/s">-4.7132643545903496</X_DOT>
                        <Y_DOT units="km/s">-0.54455583008929997</Y_DOT>
                        <Z_DOT units="km/s">6.0197473239613801</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-363T01:17:00.000Z</EPOCH>
                        <X units="km">4007.5275591546001</X>
                        <Y units="km">-3323.5518359459102</Y>
                        <Z units="km">-4375.00831921391</Z>
                        <X_DOT units="km/s">1.7186976682183801</X_DOT>
                        <Y_DOT units="km/s">6.6128907381168096</Y_DOT>
                        <Z_DOT units="km/s">-3.4459400477195001</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-363T02:17:00.000Z</EPOCH>
                        <X units="km">-3651.6479805356698</X>
                        <Y units="km">-2640.9101656143698</Y>
                        <Z units="km">5080.7607917728901</Z>
                        <X_DOT units="km/s">2.5148863564827799</X_DOT>
                        <Y_DOT units="km/s">-7.0027378508261098</Y_DOT>
                        <Z_DOT units="km/s">-1.8242455379147899</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-363T03:17:00.000Z</EPOCH>
                        <X units="km">478.47318249046998</X>
                        <Y units="km">6531.0285765993003</Y>
                        <Z units="km">-1812.65131498153</Z>
                        <X_DOT units="km/s">-4.7918766586194099</X_DOT>
                        <Y_DOT units="km/s">1.9183105304238299</Y_DOT>
                        <Z_DOT units="km/s">5.6633397281173297</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-363T04:17:00.000Z</EPOCH>
                        <X units="km">3078.1612316419901</X>
                        <Y units="km">-5326.79934134017</Y>
                        <Z units="km">-2898.6760993708799</Z>
                        <X_DOT units="km/s">3.3431282952765198</X_DOT>
                        <Y_DOT units="km/s">4.6802157165490303</Y_DOT>
                        <Z_DOT units="km/s">-5.0508025779638199</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-363T05:17:00.000Z</EPOCH>
                        <X units="km">-4224.9916838702502</X>
                        <Y units="km">-55.252426121991</Y>
                        <Z units="km">5315.0898403372203</Z>
                        <X_DOT units="km/s">0.6929721311232</X_DOT>
                        <Y_DOT units="km/s">-7.6159267883932404</Y_DOT>
                        <Z_DOT units="km/s">0.47514556322613999</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-363T06:17:00.000Z</EPOCH>
                        <X units="km">2107.7862156065198</X>
                        <Y units="km">5382.9782408453602</Y>
                        <Z units="km">-3573.7476674100099</Z>
                        <X_DOT units="km/s">-4.1831966557426501</X_DOT>
                        <Y_DOT units="km/s">4.6011226436493304</Y_DOT>
                        <Z_DOT units="km/s">4.47030164735376</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-363T07:17:00.000Z</EPOCH>
                        <X units="km">1659.04847342583</X>
                        <Y units="km">-6519.3912123249802</Y>
                        <Z units="km">-993.56064367068802</Z>
                        <X_DOT units="km/s">4.4265332844004401</X_DOT>
                        <Y_DOT units="km/s">2.02361275179917</Y_DOT>
                        <Z_DOT units="km/s">-5.9110567899761897</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-363T08:17:00.000Z</EPOCH>
                        <X units="km">-4116.3368672856604</X>
                        <Y units="km">2545.7987403339698</Y>
                        <Z units="km">4761.6440138845801</Z>
                        <X_DOT units="km/s">-1.23455562190802</X_DOT>
                        <Y_DOT units="km/s">-7.0627063288849197</Y_DOT>
                        <Z_DOT units="km/s">2.7070322900644799</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-363T09:17:00.000Z</EPOCH>
                        <X units="km">3390.8177226350399</X>
                        <Y units="km">3407.81632262225</Y>
                        <Z units="km">-4806.0772129788902</Z>
                        <X_DOT units="km/s">-2.9068751023891699</X_DOT>
                        <Y_DOT units="km/s">6.5790977688138002</Y_DOT>
                        <Z_DOT units="km/s">2.6187657871061498</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-363T10:17:00.000Z</EPOCH>
                        <X units="km">-20.186592942205301</X>
                        <Y units="km">-6715.2286955846403</Y>
                        <Z units="km">1058.86898657648</Z>
                        <X_DOT units="km/s">4.79429878435195</X_DOT>
                        <Y_DOT units="km/s">-0.95078164596994996</Y_DOT>
                        <Z_DOT units="km/s">-5.8969727760284396</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-363T11:17:00.000Z</EPOCH>
                        <X units="km">-3345.8927624340199</X>
                        <Y units="km">4758.9008715506498</Y>
                        <Z units="km">3502.7252805297999</Z>
                        <X_DOT units="km/s">-2.95534256802117</X_DOT>
                        <Y_DOT units="km/s">-5.4242033915885699</Y_DOT>
                        <Z_DOT units="km/s">4.5386605624678298</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-363T12:17:00.000Z</EPOCH>
                        <X units="km">4124.3477330595997</X>
                        <Y units="km">909.09138171432403</Y>
                        <Z units="km">-5327.8912133794502</Z>
                        <X_DOT units="km/s">-1.1732791492496399</X_DOT>
                        <Y_DOT units="km/s">7.5519031832066901</Y_DOT>
                        <Z_DOT units="km/s">0.38450697534889999</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-363T13:17:00.000Z</EPOCH>
                        <X units="km">-1688.4425953243999</X>
                        <Y units="km">-5882.7510220250497</Y>
                        <Z units="km">2953.8790683120901</Z>
                        <X_DOT units="km/s">4.3897372828355099</X_DOT>
                        <Y_DOT units="km/s">-3.7842839335334899</Y_DOT>
                        <Z_DOT units="km/s">-5.0086780860156601</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-363T14:17:00.000Z</EPOCH>
                        <X units="km">-2040.1648069760099</X>
                        <Y units="km">6244.7579288328598</Y>
                        <Z units="km">1724.0076556880499</Z>
                        <X_DOT units="km/s">-4.1950504419395402</X_DOT>
                        <Y_DOT units="km/s">-2.9492129750056102</Y_DOT>
                        <Z_DOT units="km/s">5.6981040490630299</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-363T15:17:00.000Z</EPOCH>
                        <X units="km">4194.9263946115498</X>
                        <Y units="km">-1732.8770059988601</Y>
                        <Z units="km">-5063.6441956862</Z>
                        <X_DOT units="km/s">0.74092865040356004</X_DOT>
                        <Y_DOT units="km/s">7.3731694428122498</Y_DOT>
                        <Z_DOT units="km/s">-1.9055305969623999</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-363T16:17:00.000Z</EPOCH>
                        <X units="km">-3079.0667126224598</X>
                        <Y units="km">-4147.9981284840496</Y>
                        <Z units="km">4411.0480332125499</Z>
                        <X_DOT units="km/s">3.2812392347253398</X_DOT>
                        <Y_DOT units="km/s">-6.0418594400127104</Y_DOT>
                        <Z_DOT units="km/s">-3.3789578749787199</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-363T17:17:00.000Z</EPOCH>
                        <X units="km">-409.67845494366497</X>
                        <Y units="km">6774.1521509282402</Y>
                        <Z units="km">-311.151801599522</Z>
                        <X_DOT units="km/s">-4.7543117956527698</X_DOT>
                        <Y_DOT units="km/s">-0.016604357471580001</Y_DOT>
                        <Z_DOT units="km/s">6.0117996021305498</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-363T18:17:00.000Z</EPOCH>
                        <X units="km">3593.1224295400598</X>
                        <Y units="km">-4113.42341470868</Y>
                        <Z units="km">-4052.4600715075098</Z>
                        <X_DOT units="km/s">2.5302249713968701</X_DOT>
                        <Y_DOT units="km/s">6.0691305443670798</Y_DOT>
                        <Z_DOT units="km/s">-3.9146824281310102</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-363T19:17:00.000Z</EPOCH>
                        <X units="km">-3970.2326240339798</X>
                        <Y units="km">-1775.38348326556</Y>
                        <Z units="km">5215.2548054649997</Z>
                        <X_DOT units="km/s">1.6486381323372501</X_DOT>
                        <Y_DOT units="km/s">-7.3770258563024598</Y_DOT>
                        <Z_DOT units="km/s">-1.2491391441419499</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-363T20:17:00.000Z</EPOCH>
                        <X units="km">1282.1846446955001</X>
                        <Y units="km">6264.20516051094</Y>
                        <Z units="km">-2300.4240670696299</Z>
                        <X_DOT units="km/s">-4.5449744626397797</X_DOT>
                        <Y_DOT units="km/s">2.9203597517214401</Y_DOT>
                        <Z_DOT units="km/s">5.4326367306270802</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-363T21:17:00.000Z</EPOCH>
                        <X units="km">2415.6803828214702</X>
                        <Y units="km">-5869.8344987287401</Y>
                        <Z units="km">-2442.05028667538</Z>
                        <X_DOT units="km/s">3.9105192022328099</X_DOT>
                        <Y_DOT units="km/s">3.83332836508426</Y_DOT>
                        <Z_DOT units="km/s">-5.3489032724217704</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-363T22:17:00.000Z</EPOCH>
                        <X units="km">-4219.2585306063002</X>
                        <Y units="km">872.35156989530401</Y>
                        <Z units="km">5247.2160669322302</Z>
                        <X_DOT units="km/s">-0.24497024833423001</X_DOT>
                        <Y_DOT units="km/s">-7.5842959146640503</Y_DOT>
                        <Z_DOT units="km/s">1.0663288840873</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-363T23:17:00.000Z</EPOCH>
                        <X units="km">2762.3093688795798</X>
                        <Y units="km">4793.0038590153999</Y>
                        <Z units="km">-3948.5902220739999</Z>
                        <X_DOT units="km/s">-3.6042647036750401</X_DOT>
                        <Y_DOT units="km/s">5.4079508455045699</Y_DOT>
                        <Z_DOT units="km/s">4.0498632615863501</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-364T00:17:00.000Z</EPOCH>
                        <X units="km">853.75988339882895</X>
                        <Y units="km">-6729.7986814116803</Y>
                        <Z units="km">-471.05488191456902</Z>
                        <X_DOT units="km/s">4.6589847611812996</X_DOT>
                        <Y_DOT units="km/s">1.00597523532747</Y_DOT>
                        <Z_DOT units="km/s">-5.9930890723289796</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-364T01:17:00.000Z</EPOCH>
                        <X units="km">-3787.8857497969002</X>
                        <Y units="km">3388.6273673445598</Y>
                        <Z units="km">4501.6729203243603</Z>
                        <X_DOT units="km/s">-2.0949619041818699</X_DOT>
                        <Y_DOT units="km/s">-6.6299315401283998</Y_DOT>
                        <Z_DOT units="km/s">3.2251864676220601</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-364T02:17:00.000Z</EPOCH>
                        <X units="km">3793.7555790698798</X>
                        <Y units="km">2587.9563207794399</Y>
                        <Z units="km">-5012.0717408846103</Z>
                        <X_DOT units="km/s">-2.0892684760648401</X_DOT>
                        <Y_DOT units="km/s">7.0656937841382401</Y_DOT>
                        <Z_DOT units="km/s">2.0720377548855602</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-364T03:17:00.000Z</EPOCH>
                        <X units="km">-841.32948159853299</X>
                        <Y units="km">-6560.7730144522502</Y>
                        <Z units="km">1569.1535733190799</Z>
                        <X_DOT units="km/s">4.6559931519328996</X_DOT>
                        <Y_DOT units="km/s">-1.97992535184517</Y_DOT>
                        <Z_DOT units="km/s">-5.7500385793382902</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-364T04:17:00.000Z</EPOCH>
                        <X units="km">-2747.1910994455902</X>
                        <Y units="km">5387.26512577005</Y>
                        <Z units="km">3088.9043528009502</Z>
                        <X_DOT units="km/s">-3.6047314052330499</X_DOT>
                        <Y_DOT units="km/s">-4.6571919054365898</Y_DOT>
                        <Z_DOT units="km/s">4.9073926813826301</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-364T05:17:00.000Z</EPOCH>
                        <X units="km">4214.4494126812797</X>
                        <Y units="km">-14.139159691571299</Y>
                        <Z units="km">-5335.5546550690296</Z>
                        <X_DOT units="km/s">-0.24406751145892999</X_DOT>
                        <Y_DOT units="km/s">7.6448346973242698</Y_DOT>
                        <Z_DOT units="km/s">-0.20852277803559999</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-364T06:17:00.000Z</EPOCH>
                        <X units="km">-2398.1732287067398</X>
                        <Y units="km">-5386.8803290373899</Y>
                        <Z units="km">3377.0611332593598</Z>
                        <X_DOT units="km/s">3.90285838141632</X_DOT>
                        <Y_DOT units="km/s">-4.6664670714424004</Y_DOT>
                        <Z_DOT units="km/s">-4.6551753258088002</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-364T07:17:00.000Z</EPOCH>
                        <X units="km">-1263.3359251541799</X>
                        <Y units="km">6562.1088553936497</Y>
                        <Z units="km">1216.32678021841</Z>
                        <X_DOT units="km/s">-4.5309866535464796</X_DOT>
                        <Y_DOT units="km/s">-1.9646863128191501</Y_DOT>
                        <Z_DOT units="km/s">5.8628234931493397</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-364T08:17:00.000Z</EPOCH>
                        <X units="km">3957.1451175633701</X>
                        <Y units="km">-2616.5491149365998</Y>
                        <Z units="km">-4872.3582905145304</Z>
                        <X_DOT units="km/s">1.6365601573583299</X_DOT>
                        <Y_DOT units="km/s">7.0586272281274596</Y_DOT>
                        <Z_DOT units="km/s">-2.4579780618833902</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-364T09:17:00.000Z</EPOCH>
                        <X units="km">-3565.3328702829399</X>
                        <Y units="km">-3386.7415949076299</Y>
                        <Z units="km">4685.2828260941897</Z>
                        <X_DOT units="km/s">2.52118881107168</X_DOT>
                        <Y_DOT units="km/s">-6.6404094648156304</Y_DOT>
                        <Z_DOT units="km/s">-2.8708561201792699</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-364T10:17:00.000Z</EPOCH>
                        <X units="km">421.33372404190902</X>
                        <Y units="km">6729.4701076014398</Y>
                        <Z units="km">-835.93080256733504</Z>
                        <X_DOT units="km/s">-4.7223741180386698</X_DOT>
                        <Y_DOT units="km/s">1.02929095763247</Y_DOT>
                        <Z_DOT units="km/s">5.9475394800883299</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-364T11:17:00.000Z</EPOCH>
                        <X units="km">3064.73970938192</X>
                        <Y units="km">-4820.8447651656597</Y>
                        <Z units="km">-3690.3658293439098</Z>
                        <X_DOT units="km/s">3.2520413529838699</X_DOT>
                        <Y_DOT units="km/s">5.3952590785484</Y_DOT>
                        <Z_DOT units="km/s">-4.3460287030742002</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-364T12:17:00.000Z</EPOCH>
                        <X units="km">-4155.5770112915197</X>
                        <Y units="km">-868.91035331649005</Y>
                        <Z units="km">5299.2557143610302</Z>
                        <X_DOT units="km/s">0.73638347358663003</X_DOT>
                        <Y_DOT units="km/s">-7.5975644658435604</Y_DOT>
                        <Z_DOT units="km/s">-0.66261659164648001</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-364T13:17:00.000Z</EPOCH>
                        <X units="km">2035.4836999840199</X>
                        <Y units="km">5865.1365730016196</Y>
                        <Z units="km">-2763.87750318596</Z>
                        <X_DOT units="km/s">-4.1517075170187399</X_DOT>
                        <Y_DOT units="km/s">3.8628422240487899</Y_DOT>
                        <Z_DOT units="km/s">5.1502041326302397</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-364T14:17:00.000Z</EPOCH>
                        <X units="km">1680.95662034526</X>
                        <Y units="km">-6290.5881153840201</Y>
                        <Z units="km">-1963.3315779690799</Z>
                        <X_DOT units="km/s">4.34470917360896</X_DOT>
                        <Y_DOT units="km/s">2.9045508816124501</Y_DOT>
                        <Z_DOT units="km/s">-5.5941778569845502</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-364T15:17:00.000Z</EPOCH>
                        <X units="km">-4075.7305663616298</X>
                        <Y units="km">1783.00469199299</Y>
                        <Z units="km">5128.4312267866699</Z>
                        <X_DOT units="km/s">-1.16615552082644</X_DOT>
                        <Y_DOT units="km/s">-7.3935636705964898</Y_DOT>
                        <Z_DOT units="km/s">1.64473349851637</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-364T16:17:00.000Z</EPOCH>
                        <X units="km">3320.6332038302598</X>
                        <Y units="km">4102.5091634475502</Y>
                        <Z units="km">-4283.0754222918804</Z>
                        <X_DOT units="km/s">-2.9132665068641699</X_DOT>
                        <Y_DOT units="km/s">6.1015249042987199</Y_DOT>
                        <Z_DOT units="km/s">3.5920796523363299</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-364T17:17:00.000Z</EPOCH>
                        <X units="km">27.775528455774101</X>
                        <Y units="km">-6799.3304417219097</Y>
                        <Z units="km">53.458826833329802</Z>
                        <X_DOT units="km/s">4.7379448123810697</X_DOT>
                        <Y_DOT units="km/s">-0.033624551805479998</Y_DOT>
                        <Z_DOT units="km/s">-6.0161828132342601</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-364T18:17:00.000Z</EPOCH>
                        <X units="km">-3338.4403526139199</X>
                        <Y units="km">4162.7524519758799</Y>
                        <Z units="km">4197.9453873235298</Z>
                        <X_DOT units="km/s">-2.88137590758947</X_DOT>
                        <Y_DOT units="km/s">-6.0568906685616</Y_DOT>
                        <Z_DOT units="km/s">3.71037923509668</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-364T19:17:00.000Z</EPOCH>
                        <X units="km">4070.81100101842</X>
                        <Y units="km">1712.6101064627101</Y>
                        <Z units="km">-5168.7543426713601</Z>
                        <X_DOT units="km/s">-1.2091261231113599</X_DOT>
                        <Y_DOT units="km/s">7.40501420684277</Y_DOT>
                        <Z_DOT units="km/s">1.5063587767256299</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-364T20:17:00.000Z</EPOCH>
                        <X units="km">-1630.39263871508</X>
                        <Y units="km">-6268.0150897828898</Y>
                        <Z units="km">2063.4351832300999</Z>
                        <X_DOT units="km/s">4.3667692732322498</X_DOT>
                        <Y_DOT units="km/s">-2.9708127616309601</Y_DOT>
                        <Z_DOT units="km/s">-5.5473108333932597</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-364T21:17:00.000Z</EPOCH>
                        <X units="km">-2061.1587194492399</X>
                        <Y units="km">5905.2566552799899</Y>
                        <Z units="km">2644.46212580774</Z>
                        <X_DOT units="km/s">-4.1325264673944302</X_DOT>
                        <Y_DOT units="km/s">-3.7893058957934902</Y_DOT>
                        <Z_DOT units="km/s">5.2282918225594504</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-364T22:17:00.000Z</EPOCH>
                        <X units="km">4165.7000423051204</X>
                        <Y units="km">-938.97594033467999</Y>
                        <Z units="km">-5291.7281744680204</Z>
                        <X_DOT units="km/s">0.68741757959852001</X_DOT>
                        <Y_DOT units="km/s">7.5781437566061998</Y_DOT>
                        <Z_DOT units="km/s">-0.79893592629268995</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-364T23:17:00.000Z</EPOCH>
                        <X units="km">-3024.6318327444701</X>
                        <Y units="km">-4777.36340239519</Y>
                        <Z units="km">3767.2266750437402</Z>
                        <X_DOT units="km/s">3.29069789780961</X_DOT>
                        <Y_DOT units="km/s">-5.45273126251886</Y_DOT>
                        <Z_DOT units="km/s">-4.2569397395738804</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-365T00:17:00.000Z</EPOCH>
                        <X units="km">-450.52650519512599</X>
                        <Y units="km">6741.4497053094001</Y>
                        <Z units="km">698.43093248636796</Z>
                        <X_DOT units="km/s">-4.7155300031489897</X_DOT>
                        <Y_DOT units="km/s">-0.93927294801423</Y_DOT>
                        <Z_DOT units="km/s">5.9704735573237402</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-365T01:17:00.000Z</EPOCH>
                        <X units="km">3591.2143486684799</X>
                        <Y units="km">-3446.2301245264598</Y>
                        <Z units="km">-4634.35774074646</Z>
                        <X_DOT units="km/s">2.47286563783388</X_DOT>
                        <Y_DOT units="km/s">6.5967228665535096</Y_DOT>
                        <Z_DOT units="km/s">-2.9855490151884601</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-365T02:17:00.000Z</EPOCH>
                        <X units="km">-3931.0582210982898</X>
                        <Y units="km">-2556.8246864514099</Y>
                        <Z units="km">4912.7384577238199</Z>
                        <X_DOT units="km/s">1.6840858580390301</X_DOT>
                        <Y_DOT units="km/s">-7.0989583719263596</Y_DOT>
                        <Z_DOT units="km/s">-2.3371251019884598</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-365T03:17:00.000Z</EPOCH>
                        <X units="km">1233.1846880129201</X>
                        <Y units="km">6543.5396742857702</Y>
                        <Z units="km">-1350.4385875901701</Z>
                        <X_DOT units="km/s">-4.5362562088829996</X_DOT>
                        <Y_DOT units="km/s">2.05194476559286</Y_DOT>
                        <Z_DOT units="km/s">5.8258919794065003</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-365T04:17:00.000Z</EPOCH>
                        <X units="km">2439.4513383908502</X>
                        <Y units="km">-5427.6539263463401</Y>
                        <Z units="km">-3293.5086296347799</Z>
                        <X_DOT units="km/s">3.8637794505876801</X_DOT>
                        <Y_DOT units="km/s">4.6089985707632302</Y_DOT>
                        <Z_DOT units="km/s">-4.7332431761919702</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-365T05:17:00.000Z</EPOCH>
                        <X units="km">-4204.5527642025399</X>
                        <Y units="km">54.5867912008151</Y>
                        <Z units="km">5330.9738936296199</Z>
                        <X_DOT units="km/s">-0.19586926492373</X_DOT>
                        <Y_DOT units="km/s">-7.6595179966359899</Y_DOT>
                        <Z_DOT units="km/s">-0.071257030740529997</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-365T06:17:00.000Z</EPOCH>
                        <X units="km">2720.5465257814299</X>
                        <Y units="km">5342.94171626569</Y>
                        <Z units="km">-3200.1362150918198</Z>
                        <X_DOT units="km/s">-3.6236500399976999</X_DOT>
                        <Y_DOT units="km/s">4.7249249708494601</Y_DOT>
                        <Z_DOT units="km/s">4.8174918878075896</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-365T07:17:00.000Z</EPOCH>
                        <X units="km">892.85142106278499</X>
                        <Y units="km">-6580.4308349599496</Y>
                        <Z units="km">-1465.9186273416201</Z>
                        <X_DOT units="km/s">4.6358295778661098</X_DOT>
                        <Y_DOT units="km/s">1.91428444973389</Y_DOT>
                        <Z_DOT units="km/s">-5.7846783154247996</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-365T08:17:00.000Z</EPOCH>
                        <X units="km">-3798.5618787312701</X>
                        <Y units="km">2657.6992974567302</Y>
                        <Z units="km">4959.6867850058898</Z>
                        <X_DOT units="km/s">-2.0480993951874602</X_DOT>
                        <Y_DOT units="km/s">-7.0476272938273397</Y_DOT>
                        <Z_DOT units="km/s">2.2073531225874601</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-365T09:17:00.000Z</EPOCH>
                        <X units="km">3769.6301730197201</X>
                        <Y units="km">3325.7818753924298</Y>
                        <Z units="km">-4575.7532455459004</Z>
                        <X_DOT units="km/s">-2.1277152920940301</X_DOT>
                        <Y_DOT units="km/s">6.6683691966161902</Y_DOT>
                        <Z_DOT units="km/s">3.09944480963253</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-365T10:17:00.000Z</EPOCH>
                        <X units="km">-799.29014591708903</X>
                        <Y units="km">-6726.8643946010498</Y>
                        <Z units="km">578.42924651166095</Z>
                        <X_DOT units="km/s">4.6610598295747501</X_DOT>
                        <Y_DOT units="km/s">-1.0745755176706999</Y_DOT>
                        <Z_DOT units="km/s">-5.9812682785490798</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-365T11:17:00.000Z</EPOCH>
                        <X units="km">-2778.8731711996302</X>
                        <Y units="km">4850.3674526987797</Y>
                        <Z units="km">3853.8812101052299</Z>
                        <X_DOT units="km/s">-3.57219655808967</X_DOT>
                        <Y_DOT units="km/s">-5.3568036902886798</Y_DOT>
                        <Z_DOT units="km/s">4.1597287278930102</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-365T12:17:00.000Z</EPOCH>
                        <X units="km">4213.31121774045</X>
                        <Y units="km">802.94653072518997</Y>
                        <Z units="km">-5275.1948171045897</Z>
                        <X_DOT units="km/s">-0.29074185275657</X_DOT>
                        <Y_DOT units="km/s">7.5901620566525798</Y_DOT>
                        <Z_DOT units="km/s">0.92777696211461003</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-365T13:17:00.000Z</EPOCH>
                        <X units="km">-2364.75197655691</X>
                        <Y units="km">-5845.0148469094102</Y>
                        <Z units="km">2536.71909687365</Z>
                        <X_DOT units="km/s">3.9341144726134498</X_DOT>
                        <Y_DOT units="km/s">-3.8980887866454501</Y_DOT>
                        <Z_DOT units="km/s">-5.2917229570569004</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-365T14:17:00.000Z</EPOCH>
                        <X units="km">-1308.2098179721499</X>
                        <Y units="km">6298.6821619987604</Y>
                        <Z units="km">2176.0269125935201</Z>
                        <X_DOT units="km/s">-4.5236026398565903</X_DOT>
                        <Y_DOT units="km/s">-2.8444839243621001</Y_DOT>
                        <Z_DOT units="km/s">5.4971538198076901</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-365T15:17:00.000Z</EPOCH>
                        <X units="km">3980.7416322824502</X>
                        <Y units="km">-1840.9253909443601</Y>
                        <Z units="km">-5196.9121552243196</Z>
                        <X_DOT units="km/s">1.5953042088724001</X_DOT>
                        <Y_DOT units="km/s">7.3544807689645397</Y_DOT>
                        <Z_DOT units="km/s">-1.3790606407133399</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-365T16:17:00.000Z</EPOCH>
                        <X units="km">-3551.8521213988702</X>
                        <Y units="km">-4070.2419714623602</Y>
                        <Z units="km">4119.0484456385702</Z>
                        <X_DOT units="km/s">2.5711444832073802</X_DOT>
                        <Y_DOT units="km/s">-6.1231844477146602</Y_DOT>
                        <Z_DOT units="km/s">-3.8191446576546801</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-365T17:17:00.000Z</EPOCH>
                        <X units="km">377.43277116131401</X>
                        <Y units="km">6780.2494898129899</Y>
                        <Z units="km">175.410209969872</Z>
                        <X_DOT units="km/s">-4.7454459404849896</X_DOT>
                        <Y_DOT units="km/s">0.10269442129021999</Y_DOT>
                        <Z_DOT units="km/s">6.0188322285964899</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-365T18:17:00.000Z</EPOCH>
                        <X units="km">3108.0128004009598</X>
                        <Y units="km">-4201.8003281872898</Y>
                        <Z units="km">-4352.2365782853503</Z>
                        <X_DOT units="km/s">3.22964067819475</X_DOT>
                        <Y_DOT units="km/s">5.9990567082014401</Y_DOT>
                        <Z_DOT units="km/s">-3.4825153115655798</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-365T19:17:00.000Z</EPOCH>
                        <X units="km">-4169.2660642660303</X>
                        <Y units="km">-1674.12849846223</Y>
                        <Z units="km">5092.1411512511304</Z>
                        <X_DOT units="km/s">0.78952006610618997</X_DOT>
                        <Y_DOT units="km/s">-7.4098418920075204</Y_DOT>
                        <Z_DOT units="km/s">-1.78095531326725</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-365T20:17:00.000Z</EPOCH>
                        <X units="km">2007.2868028172099</X>
                        <Y units="km">6221.7786480433097</Y>
                        <Z units="km">-1852.00471055197</Z>
                        <X_DOT units="km/s">-4.2001321510930998</X_DOT>
                        <Y_DOT units="km/s">3.0303123913530099</Y_DOT>
                        <Z_DOT units="km/s">5.6471065870658199</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-365T21:17:00.000Z</EPOCH>
                        <X units="km">1732.16722904003</X>
                        <Y units="km">-5920.2851806942299</Y>
                        <Z units="km">-2865.2067860501802</Z>
                        <X_DOT units="km/s">4.35049090109578</X_DOT>
                        <Y_DOT units="km/s">3.7281816587016801</Y_DOT>
                        <Z_DOT units="km/s">-5.0750061278096004</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-365T22:17:00.000Z</EPOCH>
                        <X units="km">-4114.8943355778802</X>
                        <Y units="km">975.09515990919704</Y>
                        <Z units="km">5311.2565074445902</Z>
                        <X_DOT units="km/s">-1.12451298218857</X_DOT>
                        <Y_DOT units="km/s">-7.5620625215845898</Y_DOT>
                        <Z_DOT units="km/s">0.52084768560643002</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2021-365T23:17:00.000Z</EPOCH>
                        <X units="km">3316.9987464198098</X>
                        <Y units="km">4711.2414594211496</Y>
                        <Z units="km">-3604.6324872837999</Z>
                        <X_DOT units="km/s">-2.9756000131758</X_DOT>
                        <Y_DOT units="km/s">5.4851822792246701</Y_DOT>
                        <Z_DOT units="km/s">4.4395117522168999</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2022-001T00:17:00.000Z</EPOCH>
                        <X units="km">73.892092018010899</X>
                        <Y units="km">-6732.7432698191396</Y>
                        <Z units="km">-955.27977439030496</Z>
                        <X_DOT units="km/s">4.7747516685704596</X_DOT>
                        <Y_DOT units="km/s">0.88809939741934996</Y_DOT>
                        <Z_DOT units="km/s">-5.9192023542398102</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2022-001T01:17:00.000Z</EPOCH>
                        <X units="km">-3396.4084360604502</X>
                        <Y units="km">3470.9820510394202</Y>
                        <Z units="km">4743.9312521044003</Z>
                        <X_DOT units="km/s">-2.86369342342077</X_DOT>
                        <Y_DOT units="km/s">-6.5577942277039298</Y_DOT>
                        <Z_DOT units="km/s">2.74639808137862</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2022-001T02:17:00.000Z</EPOCH>
                        <X units="km">4095.9229890811298</X>
                        <Y units="km">2483.8210725536601</Y>
                        <Z units="km">-4823.3141763044496</Z>
                        <X_DOT units="km/s">-1.2713721302099801</X_DOT>
                        <Y_DOT units="km/s">7.0937309401236099</Y_DOT>
                        <Z_DOT units="km/s">2.5792015527506398</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2022-001T03:17:00.000Z</EPOCH>
                        <X units="km">-1601.5307306918301</X>
                        <Y units="km">-6515.9220422728804</Y>
                        <Z units="km">1095.3136395618201</Z>
                        <X_DOT units="km/s">4.4310105656572496</X_DOT>
                        <Y_DOT units="km/s">-2.08636360170415</Y_DOT>
                        <Z_DOT units="km/s">-5.8879819556183799</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2022-001T04:17:00.000Z</EPOCH>
                        <X units="km">-2127.1513576245502</X>
                        <Y units="km">5432.4158728990296</Y>
                        <Z units="km">3473.60518470433</Z>
                        <X_DOT units="km/s">-4.1486352005810696</X_DOT>
                        <Y_DOT units="km/s">-4.5496509633701701</Y_DOT>
                        <Z_DOT units="km/s">4.5669997247819198</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2022-001T05:17:00.000Z</EPOCH>
                        <X units="km">4219.4739340147298</X>
                        <Y units="km">-119.749054832111</Y>
                        <Z units="km">-5330.4130581774698</Z>
                        <X_DOT units="km/s">0.64138237488173999</X_DOT>
                        <Y_DOT units="km/s">7.6168540392287101</Y_DOT>
                        <Z_DOT units="km/s">0.34131424274081001</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2022-001T06:17:00.000Z</EPOCH>
                        <X units="km">-3025.7862021600199</X>
                        <Y units="km">-5302.7468989057097</Y>
                        <Z units="km">2984.2479607760101</Z>
                        <X_DOT units="km/s">3.3706361954530801</X_DOT>
                        <Y_DOT units="km/s">-4.7400440257862604</Y_DOT>
                        <Z_DOT units="km/s">-4.9850793586858897</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2022-001T07:17:00.000Z</EPOCH>
                        <X units="km">-507.54343081322401</X>
                        <Y units="km">6559.2468543620698</Y>
                        <Z units="km">1686.9549301755001</Z>
                        <X_DOT units="km/s">-4.76861960422828</X_DOT>
                        <Y_DOT units="km/s">-1.8440552503745999</Y_DOT>
                        <Z_DOT units="km/s">5.7121625189623604</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2022-001T08:17:00.000Z</EPOCH>
                        <X units="km">3664.6563875379402</X>
                        <Y units="km">-2700.9215289568301</Y>
                        <Z units="km">-5051.9158079954605</Z>
                        <X_DOT units="km/s">2.4571775433486698</X_DOT>
                        <Y_DOT units="km/s">6.9795279807516302</Y_DOT>
                        <Z_DOT units="km/s">-1.9453161992840999</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2022-001T09:17:00.000Z</EPOCH>
                        <X units="km">-3966.7915712674699</X>
                        <Y units="km">-3280.8420821828499</Y>
                        <Z units="km">4431.5558056257496</Z>
                        <X_DOT units="km/s">1.7615716538083099</X_DOT>
                        <Y_DOT units="km/s">-6.66394173569208</Y_DOT>
                        <Z_DOT units="km/s">-3.3442771726039999</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2022-001T10:17:00.000Z</EPOCH>
                        <X units="km">1199.4889794989999</X>
                        <Y units="km">6677.8338928556504</Y>
                        <Z units="km">-349.010733780865</Z>
                        <X_DOT units="km/s">-4.6194420280439097</X_DOT>
                        <Y_DOT units="km/s">1.13801754281348</Y_DOT>
                        <Z_DOT units="km/s">6.0092529067010902</Z_DOT>
                    </stateVector>
                    <stateVector>
                        <EPOCH>2022-001T11:17:00.000Z</EPOCH>
                        <X units="km">2519.2728666324901</X>
                        <Y units="km">-4865.9363308052498</Y>
                        <Z units="km">-4028.8314575068898</Z>
                        <X_DOT units="km/s">3.8862125242733501</X_DOT>
                        <Y_DOT units="km/s">5.2806497687205196</Y_DOT>
                        <Z_DOT units="km/s">-3.94593288816302</Z_DOT>
                    </stateVector>
                </data>
            </segment>
        </body>
    </oem>
</ndm>
