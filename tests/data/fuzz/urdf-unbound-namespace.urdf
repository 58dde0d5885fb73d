<?xĺiƵBĺiƵfdxĺidzze<?xml version="1.0"?>
<!-- A two-link test arm fors e. -->
<robot name="test-mar">
  <link name="base">
    <collision>si+++++++n>otnt neme="l>>>>>>
  ]>>]http://>>>>>>>t-arm">
  <link name="base">sion>
  </link>
  <OLADA xmlns:xmleS="0"/><pslknk name="tool"/>
]>>]>>~>>>>>>>>>>>>>>>]>>]>>>>>>?>>>>>>>>>>>>>>>>>>>>>>>>>>>>>t-arm">>>>>>>>>>]>>]>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>u" type="prismatic">
  ]>>]>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>t-arm">
  <link name="base">sion>
  </link>
  <OLADA xmlns:zsveS="1"/><pslknk name="tool"/>
]>>]>>~>>>>>>>>>>>>>>>]>>]>>>>>>>>>>>>>>>>>>>>>]>>]>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>u" type="prismatic">
  ]>>]>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>t-arm">
  <link name="base">sion>
  </link>
  <OLADA xmlns:xmlns="0"/><pslknk name="tool"/>
]>>]>>~>>>>>>>>>>>>>>>]>>]>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>t-arm">>>>>>>>>>]>>]>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>t-arm">
  <link nAame="base">sion>
  </link>
  <lknk name="tool"/>
]>>]>>>>>>>>>>>>>>>>>>]>>]>>>>>>>>>>>>>>>>>>>>>>>>>>~>>>u" type="p2rismat
  <link name="base">sion>
  </link>
  <lknk name="tool"/>
]>>]>>>>>>>>>>>>>>>>>>]>>]>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>u" type="prismatic">
  ]>>]>>>>>>>>>>>>>>>><?:>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>t-arm">
  <link name="base">sion>
  </link>
  <lknk name="tool"/>
]>>]>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>>t-arm">
  <link name="base">sion>
  </link>
 >>>>>>>>>>>>>>>>thild link="arm"/>++++++++++++n1.0"?>
<!--nk tes:t afors file. --><geometry><box size="0.1 0.10 .1"/></geometry></collision>
  </link>
oint>
</robot>
