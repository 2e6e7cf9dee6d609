<?xml version="1.0" encoding="UTF-8"?>
<group>
  <name>Digestive system</name>
  <name lang="la">Systema digestorium</name>
  <name lang="sv">Matsmältningsorganen</name>
  <info>The digestive tract from the oesophagus to the rectum, with the liver, gallbladder and pancreas that deliver digestive juices into it.</info>
  <label>
    <id>36</id>
    <caption>Oesophagus</caption>
    <caption lang="la">Oesophagus</caption>
    <caption lang="sv">Matstrupe</caption>
    <info>A muscular tube about 25 cm long that carries swallowed food from the throat through the chest and the diaphragm into the stomach.</info>
    <color>#e3916b</color>
    <synonym>Esophagus</synonym>
    <synonym>Ösophagus</synonym>
    <synonym>Gullet</synonym>
    <synonym>Matstrupen</synonym>
  </label>
  <label>
    <id>37</id>
    <caption>Stomach</caption>
    <caption lang="la">Gaster</caption>
    <caption lang="sv">Magsäck</caption>
    <info>A J-shaped muscular bag in the left upper abdomen that stores food and starts digesting protein with acid and enzymes. In a patient lying on the back, swallowed air collects in its front part.</info>
    <color>#eeae7c</color>
    <synonym>Ventriculus</synonym>
    <synonym>Magsäcken</synonym>
  </label>
  <label>
    <id>38</id>
    <caption>Liver</caption>
    <caption lang="la">Hepar</caption>
    <caption lang="sv">Lever</caption>
    <info>The largest internal organ, under the right dome of the diaphragm. It processes nutrients, makes bile and clears toxins from the blood.</info>
    <color>#9c4a2f</color>
    <synonym>Hepar</synonym>
    <synonym>Levern</synonym>
  </label>
  <label>
    <id>39</id>
    <caption>Gallbladder</caption>
    <caption lang="la">Vesica biliaris</caption>
    <caption lang="sv">Gallblåsa</caption>
    <info>A small pear-shaped sac under the liver that stores and concentrates bile and empties it into the duodenum after a meal.</info>
    <color>#3c9a4a</color>
    <synonym>Vesica fellea</synonym>
    <synonym>Cholecyst</synonym>
  </label>
  <label>
    <id>40</id>
    <caption>Pancreas</caption>
    <caption lang="la">Pancreas</caption>
    <caption lang="sv">Bukspottkörtel</caption>
    <info>A gland that lies across the back of the abdomen behind the stomach, from the duodenum to the spleen. It makes digestive enzymes and the hormones insulin and glucagon.</info>
    <color>#f2d26b</color>
    <synonym>Bukspottskörtel</synonym>
  </label>
  <label>
    <id>41</id>
    <caption>Small intestine</caption>
    <caption lang="la">Intestinum tenue</caption>
    <caption lang="sv">Tunntarm</caption>
    <info>About six metres of coiled bowel (duodenum, jejunum and ileum) where most of the food is digested and absorbed.</info>
    <color>#f4b6a8</color>
    <synonym>Small bowel</synonym>
    <synonym>Duodenum</synonym>
    <synonym>Jejunum</synonym>
    <synonym>Ileum</synonym>
  </label>
  <label>
    <id>42</id>
    <caption>Colon</caption>
    <caption lang="la">Colon</caption>
    <caption lang="sv">Tjocktarm</caption>
    <info>The large bowel frames the small intestine: it rises on the right, crosses below the liver and stomach, and descends on the left. It absorbs water and often contains gas.</info>
    <color>#d9a36a</color>
    <synonym>Large intestine</synonym>
    <synonym>Large bowel</synonym>
    <synonym>Grovtarm</synonym>
  </label>
  <label>
    <id>43</id>
    <caption>Rectum</caption>
    <caption lang="la">Rectum</caption>
    <caption lang="sv">Ändtarm</caption>
    <info>The last part of the large bowel. It follows the curve of the sacrum and stores faeces until defecation.</info>
    <color>#c78a58</color>
    <synonym>Rektum</synonym>
  </label>
</group>
