<?xml version="1.0" encoding="UTF-8"?>
<group>
  <name>Nervous system</name>
  <name lang="la">Systema nervosum</name>
  <name lang="sv">Nervsystemet</name>
  <info>The central nervous system inside the trunk: the spinal cord in the vertebral canal.</info>
  <label>
    <id>50</id>
    <caption>Spinal cord</caption>
    <caption lang="la">Medulla spinalis</caption>
    <caption lang="sv">Ryggmärg</caption>
    <info>A cable of nerve tissue in the vertebral canal, surrounded by cerebrospinal fluid, that carries signals between the brain and the body. It ends at about the first lumbar vertebra.</info>
    <color>#f4e04d</color>
    <synonym>Medulla spinalis</synonym>
  </label>
</group>
