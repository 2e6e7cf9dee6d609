<?xml version="1.0" encoding="UTF-8"?>
<group>
  <name>Endocrine system</name>
  <name lang="la">Glandulae endocrinae</name>
  <name lang="sv">Endokrina systemet</name>
  <info>Glands that release hormones into the blood.</info>
  <label>
    <id>48</id>
    <caption>Thyroid gland</caption>
    <caption lang="la">Glandula thyroidea</caption>
    <caption lang="sv">Sköldkörtel</caption>
    <info>A butterfly-shaped gland in front of the trachea at the base of the neck. Its hormones set the metabolic rate; its iodine content makes it brighter than muscle in CT.</info>
    <color>#a8324a</color>
    <synonym>Thyroid</synonym>
  </label>
  <label>
    <id>49</id>
    <caption>Adrenal glands</caption>
    <caption lang="la">Glandulae suprarenales</caption>
    <caption lang="sv">Binjurar</caption>
    <info>Two small glands on top of the kidneys that make adrenaline and cortisol, the hormones of the stress response.</info>
    <color>#e8892a</color>
    <synonym>Suprarenal glands</synonym>
  </label>
</group>
