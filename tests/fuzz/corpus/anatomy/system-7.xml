<?xml version="1.0" encoding="UTF-8"?>
<group>
  <name>Urinary system</name>
  <name lang="la">Systema urinarium</name>
  <name lang="sv">Urinorganen</name>
  <info>The kidneys filter the blood and make urine, which flows through the ureters into the bladder.</info>
  <label>
    <id>44</id>
    <caption>Right kidney</caption>
    <caption lang="la">Ren dexter</caption>
    <caption lang="sv">Höger njure</caption>
    <info>A bean-shaped organ behind the abdominal cavity, lying a little lower than the left one because of the liver above it. Its outer cortex takes up contrast first.</info>
    <color>#8e2435</color>
    <synonym>Nephros</synonym>
  </label>
  <label>
    <id>45</id>
    <caption>Left kidney</caption>
    <caption lang="la">Ren sinister</caption>
    <caption lang="sv">Vänster njure</caption>
    <info>The left kidney, next to the spleen and the tail of the pancreas. Each kidney filters about 90 litres of blood plasma a day.</info>
    <color>#9e2b3e</color>
    <synonym>Nephros</synonym>
  </label>
  <label>
    <id>46</id>
    <caption>Ureters</caption>
    <caption lang="la">Ureteres</caption>
    <caption lang="sv">Urinledare</caption>
    <info>Two thin muscular tubes, about 25 cm long, that carry urine from the kidneys down over the psoas muscles into the bladder.</info>
    <color>#f0c040</color>
    <synonym>Ureter</synonym>
  </label>
  <label>
    <id>47</id>
    <caption>Urinary bladder</caption>
    <caption lang="la">Vesica urinaria</caption>
    <caption lang="sv">Urinblåsa</caption>
    <info>A stretchy muscular bag behind the pubic bones that stores urine. Filled with fluid it appears at about 10 HU.</info>
    <color>#f5e28a</color>
    <synonym>Bladder</synonym>
  </label>
</group>
