<!-- expect: {path}: not a readable URDF:  -->
<robot name='x'><link name='a'></robot>
