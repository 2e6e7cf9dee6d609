<group>
 <info>l&#13;.</info>ÿ</group>
