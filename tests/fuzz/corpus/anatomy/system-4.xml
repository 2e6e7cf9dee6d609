<?xml version="1.0" encoding="UTF-8"?>
<group>
  <name>Circulatory system</name>
  <name lang="la">Systema cardiovasculare</name>
  <name lang="sv">Cirkulationssystemet</name>
  <info>The heart and the great vessels. The phantom shows the blood with intravenous contrast, so the vessels are brighter than the organs.</info>
  <label>
    <id>28</id>
    <caption>Heart</caption>
    <caption lang="la">Cor</caption>
    <caption lang="sv">Hjärta</caption>
    <info>A muscular pump of four chambers that lies behind the sternum with its apex pointing forwards, down and to the left.</info>
    <color>#b22222</color>
    <synonym>Myocardium</synonym>
    <synonym>Cardia</synonym>
  </label>
  <label>
    <id>29</id>
    <caption>Pericardium</caption>
    <caption lang="la">Pericardium</caption>
    <caption lang="sv">Hjärtsäck</caption>
    <info>A double-walled sac around the heart. The thin film of fluid inside it lets the heart beat without friction.</info>
    <color>#e8a09a</color>
    <opacity>0.5</opacity>
    <synonym>Pericardial sac</synonym>
    <synonym>Perikard</synonym>
    <state>ghosted</state>
  </label>
  <label>
    <id>30</id>
    <caption>Aorta</caption>
    <caption lang="la">Aorta</caption>
    <caption lang="sv">Stora kroppspulsådern</caption>
    <info>The largest artery. It rises from the left ventricle, arches over the left main bronchus and descends in front of the spine to divide at the level of the fourth lumbar vertebra.</info>
    <color>#dc1e1e</color>
    <synonym>Aortic arch</synonym>
    <synonym>Kroppspulsådern</synonym>
  </label>
  <label>
    <id>31</id>
    <caption>Iliac arteries</caption>
    <caption lang="la">Arteriae iliacae</caption>
    <caption lang="sv">Höftbensartärer</caption>
    <info>The common iliac arteries, the end branches of the aorta, and their continuation as the external iliac arteries that carry blood to the legs.</info>
    <color>#e4473f</color>
    <synonym>Common iliac artery</synonym>
    <synonym>External iliac artery</synonym>
  </label>
  <label>
    <id>32</id>
    <caption>Pulmonary arteries</caption>
    <caption lang="la">Truncus pulmonalis et arteriae pulmonales</caption>
    <caption lang="sv">Lungartärer</caption>
    <info>The pulmonary trunk leaves the right ventricle and divides into the right and left pulmonary arteries, which carry oxygen-poor blood into the lungs.</info>
    <color>#3355cc</color>
    <synonym>Pulmonary trunk</synonym>
  </label>
  <label>
    <id>33</id>
    <caption>Superior vena cava</caption>
    <caption lang="la">Vena cava superior</caption>
    <caption lang="sv">Övre hålvenen</caption>
    <info>The large vein that returns blood from the head, neck and arms to the right atrium. It is formed by the two brachiocephalic veins.</info>
    <color>#2f6fd6</color>
    <synonym>SVC</synonym>
    <synonym>Brachiocephalic veins</synonym>
  </label>
  <label>
    <id>34</id>
    <caption>Inferior vena cava</caption>
    <caption lang="la">Vena cava inferior</caption>
    <caption lang="sv">Nedre hålvenen</caption>
    <info>The largest vein of the body. It runs to the right of the aorta, passes behind the liver and through the diaphragm, and returns blood from the lower body to the right atrium.</info>
    <color>#2457b8</color>
    <synonym>IVC</synonym>
  </label>
</group>
