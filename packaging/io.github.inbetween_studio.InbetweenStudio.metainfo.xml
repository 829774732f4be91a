<?xml version="1.0" encoding="UTF-8"?>
<!-- AppStream metainfo: what software centres show. The screenshots are
     the ones tools/screenshots.sh writes to docs/. -->
<component type="desktop-application">
  <id>io.github.inbetween_studio.InbetweenStudio</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>GPL-3.0-or-later</project_license>

  <name>Inbetween Studio</name>
  <name xml:lang="ja">中割りスタジオ</name>
  <summary>Train a network on a cut's own drawings and generate its inbetweens</summary>
  <summary xml:lang="ja">カットの絵で専用のネットワークを学習し、中割りを生成</summary>
  <developer_name>The Inbetween Studio developers</developer_name>

  <description>
    <p>
      Inbetween Studio is an inbetweening studio for animators. Load a cut, a
      folder of scanned line drawings or painted cels of one shot, check it on
      the timesheet and the onion skin, train a small convolutional network on
      that cut's own drawings in the background, and generate the in-between
      frames at quarter steps. Scrub them in context and export them with a
      timesheet.
    </p>
    <p xml:lang="ja">
      中割りスタジオは、アニメーターのための中割りツールです。スキャンした動画や彩色済みのセルを
      カット単位で読み込み、タイムシートとオニオンスキンで確認したら、そのカットの絵だけで小さな
      畳み込みネットワークをバックグラウンドで学習させ、1/4 刻みの中割りを生成します。前後の絵と
      並べてめくって確かめ、タイムシートと一緒に書き出せます。
    </p>
    <ul>
      <li>Cuts of PNG, TIFF, JPEG or BMP drawings of any size, 8 or 16 bit</li>
      <li xml:lang="ja">PNG・TIFF・JPEG・BMP の絵をサイズを問わず読み込み（8/16 ビット）</li>
      <li>Timesheet with XDTS import and export, onion skin and light table</li>
      <li xml:lang="ja">XDTS の読み書きに対応したタイムシート、オニオンスキン、ライトテーブル</li>
      <li>×2 or ×4 inbetweens; holds are repeated, never blended</li>
      <li xml:lang="ja">2 倍・4 倍の中割り。止めの絵はそのまま繰り返し、混ぜません</li>
      <li>The settings of Yagi's "A filter based approach for inbetweening" (2017), and a quick preset for a laptop</li>
      <li xml:lang="ja">Yagi の論文「A filter based approach for inbetweening」（2017）の設定と、ノート PC 向けの quick 設定</li>
      <li>The inbetween command line tool, with whole episodes on a Slurm render farm</li>
      <li xml:lang="ja">コマンドラインツール inbetween。Slurm のレンダーファームで話数まるごと処理も可能</li>
    </ul>
  </description>

  <launchable type="desktop-id">inbetween-studio.desktop</launchable>
  <icon type="stock">inbetween-studio</icon>
  <url type="homepage">https://github.com/inbetween-studio/inbetween-studio</url>
  <url type="bugtracker">https://github.com/inbetween-studio/inbetween-studio/issues</url>

  <screenshots>
    <screenshot type="default">
      <caption>A cut on the timesheet and the light table</caption>
      <caption xml:lang="ja">タイムシートとライトテーブルで見るカット</caption>
      <image>https://raw.githubusercontent.com/inbetween-studio/inbetween-studio/main/docs/screenshot-cut.png</image>
    </screenshot>
    <screenshot>
      <caption>Training the network on the cut's drawings</caption>
      <caption xml:lang="ja">カットの絵でネットワークを学習中</caption>
      <image>https://raw.githubusercontent.com/inbetween-studio/inbetween-studio/main/docs/screenshot-training.png</image>
    </screenshot>
    <screenshot>
      <caption>Generated inbetweens under the onion skin</caption>
      <caption xml:lang="ja">オニオンスキンで見る生成された中割り</caption>
      <image>https://raw.githubusercontent.com/inbetween-studio/inbetween-studio/main/docs/screenshot-generated.png</image>
    </screenshot>
  </screenshots>

  <categories>
    <category>Graphics</category>
    <category>2DGraphics</category>
  </categories>
  <keywords>
    <keyword>animation</keyword>
    <keyword>inbetween</keyword>
    <keyword>douga</keyword>
    <keyword>timesheet</keyword>
    <keyword xml:lang="ja">アニメ</keyword>
    <keyword xml:lang="ja">中割り</keyword>
    <keyword xml:lang="ja">動画</keyword>
    <keyword xml:lang="ja">タイムシート</keyword>
  </keywords>
  <provides>
    <binary>inbetween-studio</binary>
    <binary>inbetween</binary>
    <mediatype>application/x-inbetween-project</mediatype>
  </provides>
  <!-- The translations are compiled into the binaries, so AppStream cannot
       count them from installed files. -->
  <languages>
    <lang percentage="100">ja</lang>
  </languages>
  <content_rating type="oars-1.1"/>

  <releases>
    <release version="0.1.0" date="2026-12-14">
      <description>
        <p>The first release.</p>
        <ul>
          <li>Cuts, the timesheet (XDTS), the onion skin and the light table</li>
          <li>Training per cut in the background, with checkpoints and resume</li>
          <li>×2 and ×4 generation, tiled for large drawings, export with a timesheet</li>
          <li>The inbetween command: train, generate, evaluate, farm</li>
          <li>Japanese translation</li>
        </ul>
      </description>
    </release>
  </releases>
</component>
