<group><label><id>1</id><caption>Liver</caption></label></group>
